// The page of navigate's replay.html (apps/replay/replay.html, compiled in
// by CMake): a self-contained viewer whose data block holds the placeholder
// /*VOLOHM_REPLAY_DATA*/.
#pragma once

namespace volohm::apps {

const char* ReplayHtmlTemplate();

}  // namespace volohm::apps
