#pragma once
// One problem found in a scenario file: where it is and what to do about it.
#include <map>
#include <string>
#include <vector>

namespace dvlc::sim {

struct ScenarioError {
  std::string file;     // as given to the loader
  int line = 0;         // 1-based; 0 when unknown
  std::string field;    // path into the document, e.g. doors[1].segment
  std::string message;  // what is wrong and how to fix it

  // "file:line: field: message"
  std::string str() const;
};

// Field path -> 1-based line, filled by the loader so that checks made on the
// data model can still name the line of the field they complain about.
using FieldLines = std::map<std::string, int>;

}  // namespace dvlc::sim
