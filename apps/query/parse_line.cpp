#include "query/parse_line.hpp"

#include <vector>

#include "nvis/kernels/error.hpp"

namespace nvis::query {

namespace {

constexpr int number_overflow_id = 406;  // nlohmann's out_of_range.406
const std::string out_of_range_marker = "nvis: number out of double range";

// A SAX visitor that only records where parsing stopped on an overflowing
// number: the offset just past it and its text.
class OverflowFinder final : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::optional<std::size_t> end;
  std::string token;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& e) override {
    if (e.id == number_overflow_id) {
      end = position;
      token = last_token;
    }
    return false;
  }
};

// The line with every overflowing number replaced by the marker, and the
// first of them; nullopt when an overflow could not be located.
std::optional<ParsedLine> parse_without_overflows(std::string text) {
  std::optional<std::string> first;
  while (true) {
    OverflowFinder finder;
    nlohmann::json::sax_parse(text, &finder);
    if (!finder.end) break;
    const std::size_t size = finder.token.size();
    if (*finder.end < size || text.compare(*finder.end - size, size, finder.token) != 0) return std::nullopt;
    if (!first) first = finder.token;
    // Rebuilt rather than replace()d: GCC 12 warns falsely on that (PR 105329).
    text = text.substr(0, *finder.end - size) + '"' + out_of_range_marker + '"' + text.substr(*finder.end);
  }
  if (!first) return std::nullopt;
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
  try {
    return ParsedLine{nlohmann::json::parse(line), std::nullopt};
  } catch (const nlohmann::json::out_of_range& e) {
    if (e.id != number_overflow_id) throw not_json(line, e);
    if (auto repaired = parse_without_overflows(line)) return *std::move(repaired);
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
    if (v->is_string() && v->get_ref<const std::string&>() == out_of_range_marker) return false;
    if (v->is_structured())
      for (const auto& child : *v) pending.push_back(&child);
  }
  return true;
}

}  // namespace nvis::query
