// CSV files read back as columns (csv_columns.hpp).
#include "framework/eval/csv_columns.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace hanav::framework::eval {

namespace {

// Calls `row(fields)` for every row of `text` (the fields' buffer is reused between calls); true when
// the text does not end with a line break (its last row is then handed over too).
template <typename RowFn>
bool for_each_row(std::string_view text, RowFn&& row_fn) {
  std::vector<std::string> row;
  std::size_t used = 0;  // fields of `row` in use (the others keep their capacity)
  const auto field = [&]() -> std::string& {
    if (used == row.size()) row.emplace_back();
    std::string& f = row[used];
    f.clear();
    return f;
  };
  const auto end_row = [&] {
    row.resize(used);
    row_fn(row);
    used = 0;
  };
  std::string* current = &field();
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c != '"') {
        *current += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        *current += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      ++used;
      current = &field();
    } else if (c == '\n') {
      ++used;
      end_row();
      current = &field();
    } else if (c != '\r') {
      *current += c;
    }
  }
  const bool unterminated = !text.empty() && text.back() != '\n';
  if (unterminated) {
    ++used;
    end_row();
  }
  return unterminated;
}

}  // namespace

std::vector<std::vector<std::string>> csv_rows(std::string_view text, bool& unterminated) {
  std::vector<std::vector<std::string>> rows;
  unterminated = for_each_row(text, [&](const std::vector<std::string>& row) { rows.push_back(row); });
  return rows;
}

CsvColumns csv_columns(std::string_view text, const std::vector<std::string>& numeric,
                       const std::vector<std::string>* texts) {
  CsvColumns out;
  std::vector<std::string> header;
  std::vector<bool> is_number;
  std::vector<double> values;
  std::vector<std::vector<double>*> number_columns;
  std::vector<std::vector<std::string>*> text_columns;
  bool first = true;
  out.unterminated = for_each_row(text, [&](const std::vector<std::string>& row) {
    if (first) {  // the header
      first = false;
      header = row;
      for (const std::string& n : numeric) {
        if (std::find(header.begin(), header.end(), n) == header.end()) out.missing_columns.push_back(n);
      }
      is_number.resize(header.size());
      values.resize(header.size());
      for (std::size_t c = 0; c < header.size(); ++c) {
        is_number[c] = std::find(numeric.begin(), numeric.end(), header[c]) != numeric.end();
        number_columns.push_back(is_number[c] ? &out.numbers[header[c]] : nullptr);
        const bool kept = !is_number[c] && (texts == nullptr || std::find(texts->begin(), texts->end(), header[c]) != texts->end());
        text_columns.push_back(kept ? &out.texts[header[c]] : nullptr);
      }
      return;
    }
    bool ok = row.size() == header.size();
    for (std::size_t c = 0; ok && c < header.size(); ++c) {
      if (!is_number[c]) continue;
      const std::string& f = row[c];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), values[c]);
      ok = !f.empty() && ec == std::errc() && end == f.data() + f.size() && std::isfinite(values[c]);
    }
    if (!ok) {
      ++out.skipped;
      return;
    }
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (is_number[c]) number_columns[c]->push_back(values[c]);
      else if (text_columns[c] != nullptr) text_columns[c]->push_back(row[c]);
    }
    ++out.rows;
  });
  return out;
}

}  // namespace hanav::framework::eval
