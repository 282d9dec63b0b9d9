#include "core/csv_table.h"

#include <charconv>
#include <cmath>

#include "core/atomic_file.h"
#include "core/check.h"

namespace volohm::core {
namespace {

std::string Quote(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void AppendRow(const std::vector<std::string>& fields, std::string& out) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += Quote(fields[i]);
  }
  out += '\n';
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> header)
    : header_(std::move(header)) {
  VOLOHM_DEMAND(!header_.empty());
}

void CsvTable::AddRow(std::vector<std::string> fields) {
  VOLOHM_DEMAND(fields.size() == header_.size());
  rows_.push_back(std::move(fields));
}

std::string CsvTable::ToString() const {
  std::string out;
  AppendRow(header_, out);
  for (const auto& row : rows_) AppendRow(row, out);
  return out;
}

void CsvTable::WriteAtomically(const std::string& path) const {
  WriteFileAtomically(path, ToString());
}

std::string FormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace volohm::core
