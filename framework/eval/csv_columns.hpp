// Reads the CSV files of a run folder back (log_io.hpp writes them) as columns, for the episode
// player. RFC 4180 quoting (text.hpp csv_field). A row whose field count differs from the header's,
// or whose numeric field does not parse as a finite number, is skipped and counted: a truncated file
// ends in such a row.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hanav::framework::eval {

struct CsvColumns {
  std::size_t rows = 0;
  std::map<std::string, std::vector<double>> numbers;     // the requested numeric columns
  std::map<std::string, std::vector<std::string>> texts;  // the other columns kept (see csv_columns)
  std::size_t skipped = 0;  // malformed rows
  bool unterminated = false;  // the text does not end with a line break
  std::vector<std::string> missing_columns;  // requested numeric columns the header lacks
};

// Splits `text` into rows of fields (quoted fields may hold commas, quotes and line breaks).
std::vector<std::vector<std::string>> csv_rows(std::string_view text, bool& unterminated);

// The columns of `text` (a header row first); `numeric` names the columns read as numbers, `texts`
// the other columns kept as text (null: all of them; the rest are skipped, not stored).
CsvColumns csv_columns(std::string_view text, const std::vector<std::string>& numeric,
                       const std::vector<std::string>* texts = nullptr);

}  // namespace hanav::framework::eval
