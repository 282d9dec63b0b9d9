// A CSV table built in memory and written atomically (RFC 4180 quoting where
// needed).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

namespace volohm::core {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);

  // Appends one row; it must have as many fields as the header.
  void AddRow(std::vector<std::string> fields);

  int num_rows() const { return static_cast<int>(rows_.size()); }
  std::string ToString() const;
  void WriteAtomically(const std::string& path) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Shortest text that reads back as the same double ("nan" and "inf" as such).
std::string FormatDouble(double value);

}  // namespace volohm::core
