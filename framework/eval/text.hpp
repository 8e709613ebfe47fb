// Small text helpers shared by the eval writers: XML/HTML escaping, CSV quoting, fixed-precision
// numbers that print the same on every platform.
#pragma once

#include <string>
#include <string_view>

namespace hanav::framework::eval {

// Escapes & < > " ' for XML/HTML text and attribute values.
std::string escape_xml(std::string_view text);

// Quotes a CSV field when it holds a comma, quote, CR or LF (RFC 4180), doubling inner quotes.
std::string csv_field(std::string_view text);

// `value` with `precision` decimals ("-0.000" printed as "0.000"); `missing` for NaN, "inf"/"-inf"
// for infinities.
std::string fixed(double value, int precision, std::string_view missing = "");

}  // namespace hanav::framework::eval
