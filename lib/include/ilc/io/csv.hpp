// Fast, exact number formatting for CSV files: the shortest text that reads back to the same
// double (std::to_chars), so replayed draws and re-read signals are bit-identical.
#pragma once

#include <string>

namespace ilc {

void append_number(std::string& out, double v);
void append_number(std::string& out, long v);

}  // namespace ilc
