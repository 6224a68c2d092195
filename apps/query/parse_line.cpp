#include "query/parse_line.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "nvis/kernels/error.hpp"

namespace nvis::query {

namespace {

constexpr int number_overflow_id = 406;  // nlohmann's out_of_range.406
const std::string refused_marker = "nvis: refused number";

// A number's place in the line: [begin, begin + size).
struct Token {
  std::size_t begin, size;
};

bool number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
}

// f(token) for each number token of the line, in one pass: outside
// strings, a run of number characters that starts with '-' or a digit. In
// valid JSON these are exactly its numbers; invalid JSON fails to parse
// whatever they are.
template <class F>
void for_each_number(const std::string& line, F&& f) {
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i + 1;
      while (end < line.size() && number_char(line[end])) ++end;
      f(Token{i, end - i});
      i = end - 1;
    }
  }
}

bool has_long_number(const std::string& line) {
  bool found = false;
  for_each_number(line, [&found](const Token& t) { found = found || t.size > max_number_chars; });
  return found;
}

// Is the token a number nlohmann refuses as out of the double range? It
// converts with strtod and refuses an infinite result; so does this.
bool overflows(const std::string& line, const Token& t) {
  const std::string text = line.substr(t.begin, t.size);
  return std::isinf(std::strtod(text.c_str(), nullptr));
}

// The rule a number token breaks, if any.
const char* refusal(const std::string& line, const Token& t) {
  if (t.size > max_number_chars) return "number.too_long";
  if (overflows(line, t)) return "number.range";
  return nullptr;
}

std::string refusal_message(const std::string& rule, const std::string& token) {
  if (rule == "number.range") return "the number " + token + " is outside the double range";
  return "the number " + token.substr(0, 24) + "... has " + std::to_string(token.size()) +
         " characters, more than the " + std::to_string(max_number_chars) +
         " allowed (every double has an exact decimal form of at most 1,077)";
}

// The line with every refused number replaced by the marker string, built
// in one pass and parsed once (it was parsed again per number: a line of
// 20,000 out-of-range numbers took 48 s); nullopt when none is refused.
std::optional<ParsedLine> parse_with_refusals(const std::string& line) {
  std::string text;
  std::optional<RefusedNumber> first;
  std::size_t copied = 0;
  for_each_number(line, [&](const Token& t) {
    const char* rule = refusal(line, t);
    if (!rule) return;
    if (!first) first = RefusedNumber{rule, refusal_message(rule, line.substr(t.begin, t.size))};
    text.append(line, copied, t.begin - copied);
    text += '"' + refused_marker + '"';
    copied = t.begin + t.size;
  });
  if (!first) return std::nullopt;
  text.append(line, copied, std::string::npos);
  return ParsedLine{nlohmann::json::parse(text, nullptr, false), first};
}

Error not_json(const std::string& line, const nlohmann::json::exception& e) {
  std::string message = std::string("the line is not valid JSON: ") + e.what();
  if (line.find("NaN") != std::string::npos || line.find("Infinity") != std::string::npos)
    message += " (NaN and infinities are not JSON numbers, and the protocol refuses them)";
  return Error("json.parse", message);
}

}  // namespace

ParsedLine parse_line(const std::string& line) {
  if (line.size() > max_line_bytes)
    throw Error("line.too_long",
                "the line is longer than the " + std::to_string(max_line_bytes) + " bytes allowed");
  if (has_long_number(line))
    if (auto refused = parse_with_refusals(line)) return *std::move(refused);
  try {
    return ParsedLine{nlohmann::json::parse(line), std::nullopt};
  } catch (const nlohmann::json::out_of_range& e) {
    if (e.id != number_overflow_id) throw not_json(line, e);
    if (auto refused = parse_with_refusals(line)) return *std::move(refused);
    throw Error("number.range", "the line has a number outside the double range");
  } catch (const nlohmann::json::exception& e) {
    throw not_json(line, e);
  }
}

bool is_as_sent(const nlohmann::json& value) {
  std::vector<const nlohmann::json*> pending{&value};
  while (!pending.empty()) {
    const nlohmann::json* v = pending.back();
    pending.pop_back();
    if (v->is_string() && v->get_ref<const std::string&>() == refused_marker) return false;
    if (v->is_structured())
      for (const auto& child : *v) pending.push_back(&child);
  }
  return true;
}

}  // namespace nvis::query
