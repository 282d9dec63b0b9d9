// A plain-text table for the terminal: columns padded to their widest cell.
#pragma once

#include <string>
#include <vector>

namespace volohm::core {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header);

  // Appends a row; missing trailing cells are left blank.
  void AddRow(std::vector<std::string> cells);

  // Header, a rule of dashes, then the rows. Text columns align left, numeric
  // ones right.
  std::string Render() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// `value` with `decimals` digits after the point; "-" for NaN, "inf" for
// infinity.
std::string Fixed(double value, int decimals);

// A p-value with 4 decimals, "<1e-4" below that, "-" for NaN.
std::string FormatPValue(double p);

}  // namespace volohm::core
