// Writes the scenario key reference (docs/guide/scenario-keys.md) to stdout, or with --check FILE
// exits 1 when FILE differs from it (the CTest docs.scenario_keys).
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "ilc/front/scenario_file.hpp"

int main(int argc, char** argv) {
  const std::string page = ilc::scenario_key_reference();
  if (argc == 1) {
    std::cout << page;
    return 0;
  }
  if (argc != 3 || std::string(argv[1]) != "--check") {
    std::cerr << "usage: " << argv[0] << " [--check FILE]\n";
    return 2;
  }
  std::ifstream in(argv[2], std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in || text.str() != page) {
    std::cerr << argv[2] << " differs from the field tables: remake it with `" << argv[0] << " > " << argv[2]
              << "`\n";
    return 1;
  }
  return 0;
}
