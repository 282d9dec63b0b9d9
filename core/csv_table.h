// A CSV table built in memory and written atomically (RFC 4180 quoting where
// needed).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/atomic_file.h"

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

// One field of a CsvStreamWriter row, formatted straight into the row: text
// (quoted where needed), an integer (as std::to_string writes it) or a double
// (as FormatDouble writes it). It holds a view of its text: make one only as
// an AddRow argument.
class CsvField {
 public:
  CsvField(std::string_view text) : kind_(Kind::kText), text_(text) {}
  CsvField(const std::string& text) : CsvField(std::string_view(text)) {}
  CsvField(const char* text) : CsvField(std::string_view(text)) {}
  template <typename Integer,
            std::enable_if_t<std::is_integral_v<Integer> &&
                                 !std::is_same_v<Integer, char>,
                             int> = 0>
  CsvField(Integer value)
      : kind_(std::is_signed_v<Integer> ? Kind::kSigned : Kind::kUnsigned),
        signed_(static_cast<int64_t>(value)),
        unsigned_(static_cast<uint64_t>(value)) {}
  CsvField(double value) : kind_(Kind::kReal), real_(value) {}

  void AppendTo(std::string& out) const;

 private:
  enum class Kind { kText, kSigned, kUnsigned, kReal };
  Kind kind_;
  std::string_view text_;
  int64_t signed_ = 0;
  uint64_t unsigned_ = 0;
  double real_ = 0;
};

// A CSV table written as its rows come (for tables too large to hold), to
// a file that appears whole when Commit renames it over `path`
// (AtomicFileWriter); without a Commit, nothing is written.
class CsvStreamWriter {
 public:
  CsvStreamWriter(const std::string& path, std::vector<std::string> header);
  // One row; it must have as many fields as the header.
  void AddRow(const std::vector<std::string>& fields);
  // The same, with no string made per field (a million rows want it).
  void AddRow(std::initializer_list<CsvField> fields);
  void Commit();

 private:
  void Flush();
  size_t columns_;
  AtomicFileWriter file_;
  std::string buffer_;
};

// A CSV file read back: its header and rows (RFC 4180 quotes honoured). Every
// accessor's error names the file, the line and the column.
class CsvDocument {
 public:
  // Throws InputError when the file cannot be read, is empty, or a row's
  // field count differs from the header's.
  static CsvDocument Read(const std::string& path);
  int num_rows() const { return static_cast<int>(rows_.size()); }
  // The index of `name`; throws InputError when the header lacks it.
  int Column(const std::string& name) const;
  const std::string& Text(int row, int column) const;
  // The field as a number ("nan", "inf" accepted); throws InputError when it
  // is not one.
  double Number(int row, int column) const;
  int Integer(int row, int column) const;

 private:
  std::string Where(int row, int column) const;
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Shortest text that reads back as the same double ("nan" and "inf" as such).
std::string FormatDouble(double value);

}  // namespace volohm::core
