// The --out directory of one run, claimed before any work: created if
// needed, proven writable, refused when it is one of the run's inputs, and
// locked for the run, so that two runs never mix their files in one place.
#pragma once

#include <string>
#include <vector>

namespace volohm::core {

// What to do with an --out that holds an earlier run's results (its
// summary.json or, for compare, runs.jsonl): every command refuses it unless
// --force says to write over them (or compare's --resume to go on with them).
enum class EarlierResults { kRefuse, kOverwrite };

class OutputDir {
 public:
  // Claims `dir`. Throws InputError naming it when it cannot be created or
  // written, when it is the same directory as one of `inputs` (directories
  // the run reads), when it holds an earlier run's results and `earlier` is
  // kRefuse, or when another run holds it (naming that run's PID). The lock
  // is an advisory flock on DIR/.volohm.lock, which holds the PID.
  explicit OutputDir(const std::string& dir,
                     const std::vector<std::string>& inputs = {},
                     EarlierResults earlier = EarlierResults::kRefuse);
  // Releases the lock and removes the lock file; the directories this claim
  // created and the run left empty (it was refused) are removed too.
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& path() const { return dir_; }

 private:
  std::string dir_;
  std::string lock_path_;
  int lock_fd_ = -1;
  bool created_ = false;
  std::string top_created_;  // the highest directory the claim created

  void RemoveCreatedIfEmpty() const;
};

}  // namespace volohm::core
