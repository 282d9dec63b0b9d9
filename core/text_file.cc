#include "core/text_file.h"

#include <fstream>
#include <sstream>

#include "core/check.h"

namespace volohm::core {

std::string ReadTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  VOLOHM_THROW_UNLESS(in.good(), path << ": cannot open the " << what
                                      << "; expected a readable file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace volohm::core
