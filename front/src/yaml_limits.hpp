// Size bounds of a scenario's YAML text, checked while it is read: yaml-cpp's YAML::Load builds
// every node first (about 500 bytes each), so a 24 MB file with a 12,000,000-entry list took 5.7 GB
// and minutes before parse_scenario could refuse it. check_yaml_limits streams the text through
// yaml-cpp's event parser, which keeps no nodes, and stops at the first event that breaks a bound.
#pragma once

#include <cstdint>
#include <istream>
#include <string>

namespace ilc {

// The largest scenario file read (load_scenario_file, parse_scenario). The largest legitimate
// scenario is one at kMaxYamlNodes: 6,000,000 numbers as scenario_to_yaml writes them (at most 17
// significant digits, ", " between them: at most 25 bytes a number, about 21 on average) are
// under 150 MB; 256 MiB leaves room for comments and indentation.
constexpr std::uint64_t kMaxScenarioBytes = 256ull << 20;

// Throws InputError("scenario: <field path>: <bound broken> (<why the bound is right>)") for:
// a list longer than its bound, a mapping with more than 100 keys, nesting deeper than 10, more
// than kMaxYamlNodes nodes in all (an alias counts as many nodes as its anchor holds, so an
// "aliases of aliases" expansion is caught), more than one YAML document (a second '---', or
// text after '...'). Throws YAML::Exception for text that is not YAML. Reads `in` to its end.
void check_yaml_limits(std::istream& in);

// Every node of the text, expanded aliases included (see yaml_limits.cpp for why).
constexpr std::uint64_t kMaxYamlNodes = 6000000;

}  // namespace ilc
