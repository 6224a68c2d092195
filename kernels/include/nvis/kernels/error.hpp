#pragma once
// The library's one exception type. `rule()` names the rule the input broke
// (for example "face.coplanar"), so callers and tests can tell errors apart
// without parsing the message; `what()` is the sentence for a person.
#include <stdexcept>
#include <string>

namespace nvis {

class Error : public std::runtime_error {
 public:
  Error(std::string rule, const std::string& message)
      : std::runtime_error(message), rule_(std::move(rule)) {}
  const std::string& rule() const { return rule_; }

 private:
  std::string rule_;
};

}  // namespace nvis
