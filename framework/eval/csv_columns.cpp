// CSV files read back as columns (csv_columns.hpp).
#include "framework/eval/csv_columns.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace hanav::framework::eval {

std::vector<std::vector<std::string>> csv_rows(std::string_view text, bool& unterminated) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      row.push_back(std::move(field));
      field.clear();
      rows.push_back(std::move(row));
      row.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  unterminated = !text.empty() && text.back() != '\n';
  if (unterminated) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

CsvColumns csv_columns(std::string_view text, const std::vector<std::string>& numeric) {
  CsvColumns out;
  std::vector<std::vector<std::string>> rows = csv_rows(text, out.unterminated);
  if (rows.empty()) return out;
  const std::vector<std::string>& header = rows.front();
  for (const std::string& n : numeric) {
    if (std::find(header.begin(), header.end(), n) == header.end()) out.missing_columns.push_back(n);
  }
  std::vector<bool> is_number(header.size());
  for (std::size_t c = 0; c < header.size(); ++c)
    is_number[c] = std::find(numeric.begin(), numeric.end(), header[c]) != numeric.end();
  std::vector<double> values(header.size());
  std::vector<std::vector<double>*> number_columns(header.size(), nullptr);
  std::vector<std::vector<std::string>*> text_columns(header.size(), nullptr);
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (is_number[c]) number_columns[c] = &out.numbers[header[c]];
    else text_columns[c] = &out.texts[header[c]];
  }
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    bool ok = row.size() == header.size();
    for (std::size_t c = 0; ok && c < header.size(); ++c) {
      if (!is_number[c]) continue;
      const std::string& f = row[c];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), values[c]);
      ok = !f.empty() && ec == std::errc() && end == f.data() + f.size() && std::isfinite(values[c]);
    }
    if (!ok) {
      ++out.skipped;
      continue;
    }
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (is_number[c]) number_columns[c]->push_back(values[c]);
      else text_columns[c]->push_back(row[c]);
    }
    ++out.rows;
  }
  return out;
}

}  // namespace hanav::framework::eval
