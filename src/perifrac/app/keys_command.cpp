// `perifrac keys`: every key of the case file from the parameter table
// (io/parameter_table.hpp), as text, JSON or docs/case-file.md's Markdown tables.
#include <cstdio>

#include "perifrac/app/commands.hpp"
#include "perifrac/io/parameter_table.hpp"

namespace perifrac {

int keys_command(KeysFormat format) {
  const std::string text = format == KeysFormat::json       ? parameters_json()
                           : format == KeysFormat::markdown ? parameters_markdown()
                                                            : parameters_text();
  std::fputs(text.c_str(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace perifrac
