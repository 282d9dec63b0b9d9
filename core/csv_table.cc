#include "core/csv_table.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/text_file.h"

namespace volohm::core {
namespace {

void AppendQuoted(std::string_view field, std::string& out) {
  if (field.find_first_of(",\"\n\r") == std::string_view::npos) {
    out += field;
    return;
  }
  out += '"';
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void AppendRow(const std::vector<std::string>& fields, std::string& out) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    AppendQuoted(fields[i], out);
  }
  out += '\n';
}

// The text FormatDouble returns, appended.
void AppendDouble(double value, std::string& out) {
  if (std::isnan(value)) {
    out += "nan";
  } else if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
  } else {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
  }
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

namespace {

// A header's width, checked before any file is made for it.
size_t Columns(const std::vector<std::string>& header) {
  VOLOHM_DEMAND(!header.empty());
  return header.size();
}

}  // namespace

CsvStreamWriter::CsvStreamWriter(const std::string& path,
                                 std::vector<std::string> header)
    : columns_(Columns(header)), file_(path) {
  AppendRow(header, buffer_);
}

void CsvStreamWriter::AddRow(const std::vector<std::string>& fields) {
  VOLOHM_DEMAND(fields.size() == columns_);
  AppendRow(fields, buffer_);
  if (buffer_.size() >= (1 << 16)) Flush();
}

void CsvStreamWriter::AddRow(std::initializer_list<CsvField> fields) {
  VOLOHM_DEMAND(fields.size() == columns_);
  bool first = true;
  for (const CsvField& field : fields) {
    if (!first) buffer_ += ',';
    first = false;
    field.AppendTo(buffer_);
  }
  buffer_ += '\n';
  if (buffer_.size() >= (1 << 16)) Flush();
}

void CsvField::AppendTo(std::string& out) const {
  switch (kind_) {
    case Kind::kText:
      AppendQuoted(text_, out);
      return;
    case Kind::kSigned:
    case Kind::kUnsigned: {
      char buffer[24];
      const auto result =
          kind_ == Kind::kSigned
              ? std::to_chars(buffer, buffer + sizeof(buffer), signed_)
              : std::to_chars(buffer, buffer + sizeof(buffer), unsigned_);
      out.append(buffer, result.ptr);
      return;
    }
    case Kind::kReal:
      AppendDouble(real_, out);
      return;
  }
}

void CsvStreamWriter::Flush() {
  file_.Write(buffer_);
  buffer_.clear();
}

void CsvStreamWriter::Commit() {
  Flush();
  file_.Commit();
}

std::string FormatDouble(double value) {
  std::string text;
  AppendDouble(value, text);
  return text;
}

namespace {

// Splits `text` into records of fields; quoted fields may hold commas,
// doubled quotes and newlines.
std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
      continue;
    }
    if (ch == '"') {
      quoted = true;
      any = true;
    } else if (ch == ',') {
      record.push_back(field);
      field.clear();
      any = true;
    } else if (ch == '\n' || ch == '\r') {
      if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        record.push_back(field);
        records.push_back(record);
      }
      record.clear();
      field.clear();
      any = false;
    } else {
      field += ch;
      any = true;
    }
  }
  if (any || !field.empty()) {
    record.push_back(field);
    records.push_back(record);
  }
  return records;
}

}  // namespace

CsvDocument CsvDocument::Read(const std::string& path) {
  CsvDocument doc;
  doc.path_ = path;
  auto records = ParseCsv(ReadTextFile(path, "CSV file"));
  VOLOHM_THROW_UNLESS(!records.empty(), path << ": the CSV file is empty");
  doc.header_ = records.front();
  for (size_t i = 1; i < records.size(); ++i) {
    VOLOHM_THROW_UNLESS(records[i].size() == doc.header_.size(),
                        path << ":" << i + 1 << ": " << records[i].size()
                             << " fields; the header has "
                             << doc.header_.size());
    doc.rows_.push_back(std::move(records[i]));
  }
  return doc;
}

int CsvDocument::Column(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  VOLOHM_THROW_UNLESS(false,
                      path_ << ": the header has no column '" << name << "'");
  return -1;
}

std::string CsvDocument::Where(int row, int column) const {
  return path_ + ":" + std::to_string(row + 2) + ": column '" +
         header_[column] + "'";
}

const std::string& CsvDocument::Text(int row, int column) const {
  return rows_.at(row).at(column);
}

double CsvDocument::Number(int row, int column) const {
  const std::string& text = Text(row, column);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  VOLOHM_THROW_UNLESS(!text.empty() && end == text.c_str() + text.size(),
                      Where(row, column)
                          << ": '" << text << "' is not a number");
  return value;
}

int CsvDocument::Integer(int row, int column) const {
  const double value = Number(row, column);
  VOLOHM_THROW_UNLESS(std::isfinite(value) && value == std::floor(value) &&
                          std::fabs(value) < 2e9,
                      Where(row, column) << ": '" << Text(row, column)
                                         << "' is not an integer");
  return static_cast<int>(value);
}

}  // namespace volohm::core
