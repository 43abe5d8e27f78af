#pragma once
#include <string>

namespace perifrac {

struct SourceRef {  // where a value came from in the case file
  int line = 0;
  int column = 0;
  std::string key;
};

}  // namespace perifrac
