#include "core/job/json_text.h"

#include <cstdio>
#include <vector>

#include "core/invalid_argument.h"

namespace foid {
namespace {

using nlohmann::json;

// nlohmann's messages quote the last token read, which may be the very bytes that broke
// UTF-8; an error must never carry them on (json::dump would throw on it). The token may also
// be a whole 16 MiB string: a message keeps its first kQuotedBytes.
constexpr std::size_t kQuotedBytes = 200;

std::string PrintableAscii(std::string_view text) {
  std::string out;
  if (text.size() > kQuotedBytes) return PrintableAscii(text.substr(0, kQuotedBytes)) + "...";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out.push_back(c);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      out += escaped;
    }
  }
  return out;
}

// Builds the document from nlohmann's SAX events (its parser is iterative), so the depth is
// checked as each container opens, before anything below it exists, and the path of the
// value being read is known when a number overflows.
class BoundedDocumentBuilder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  BoundedDocumentBuilder(const std::string& document, int max_depth)
      : document_(document), max_depth_(max_depth) {}

  json TakeDocument() { return std::move(root_); }

  bool null() { return Put(nullptr); }
  bool boolean(bool value) { return Put(value); }
  bool number_integer(number_integer_t value) { return Put(value); }
  bool number_unsigned(number_unsigned_t value) { return Put(value); }
  bool number_float(number_float_t value, const string_t&) { return Put(value); }
  bool string(string_t& value) { return Put(std::move(value)); }
  bool binary(binary_t& value) { return Put(json::binary(std::move(value))); }
  bool start_object(std::size_t) { return Open(json::object()); }
  bool start_array(std::size_t) { return Open(json::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }
  bool key(string_t& key) {
    keys_.back() = std::move(key);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const json::exception& error) {
    if (error.id == 406) {  // out_of_range: "number overflow parsing '1e400'"
      throw InvalidArgument(PathOrDocument(),
                            "must be a number within the range of a double, ±1.8e308 (got " +
                                PrintableAscii(last_token) + ")");
    }
    const std::string at = open_.empty() ? "" : " (in " + PathOrDocument() + ")";
    throw InvalidArgument(document_, "must be JSON" + at + ": " + PrintableAscii(error.what()) +
                                         " [byte " + std::to_string(position) + "]");
  }

 private:
  // The path of the value about to be read: keys and indices of the open containers.
  std::string PathOrDocument() const {
    std::string path;
    for (std::size_t level = 0; level < open_.size(); ++level) {
      const json& container = *open_[level];
      if (container.is_object()) {
        if (!path.empty()) path += '.';
        path += PrintableAscii(keys_[level]);
      } else {
        const std::size_t index =
            level + 1 < open_.size() ? container.size() - 1 : container.size();
        path += "[" + std::to_string(index) + "]";
      }
    }
    return path.empty() ? document_ : path;
  }

  template <typename Value>
  json* Insert(Value&& value) {
    if (open_.empty()) {
      root_ = json(std::forward<Value>(value));
      return &root_;
    }
    json& container = *open_.back();
    if (container.is_array()) {
      container.emplace_back(std::forward<Value>(value));
      return &container.back();
    }
    json& slot = container[keys_.back()];  // a repeated key: the last value wins, as in json::parse
    slot = json(std::forward<Value>(value));
    return &slot;
  }

  template <typename Value>
  bool Put(Value&& value) {
    Insert(std::forward<Value>(value));
    return true;
  }

  bool Open(json container) {
    if (static_cast<int>(open_.size()) >= max_depth_) {
      throw InvalidArgument(document_, "must nest at most " + std::to_string(max_depth_) +
                                           " arrays and objects");
    }
    // Pointers stay valid: a parent receives nothing while its last child is still open.
    open_.push_back(Insert(std::move(container)));
    keys_.emplace_back();
    return true;
  }

  bool Close() {
    open_.pop_back();
    keys_.pop_back();
    return true;
  }

  const std::string& document_;
  const int max_depth_;
  json root_;
  std::vector<json*> open_;
  std::vector<std::string> keys_;  // the current key of each open object ("" for arrays)
};

}  // namespace

json ParseJsonText(std::string_view text, const std::string& document,
                   const JsonTextLimits& limits) {
  Require(text.size() <= limits.max_bytes, document,
          "must be at most " + std::to_string(limits.max_bytes) + " bytes (got " +
              std::to_string(text.size()) + ")");
  BoundedDocumentBuilder builder(document, limits.max_depth);
  json::sax_parse(text.begin(), text.end(), &builder);
  return builder.TakeDocument();
}

json ErrorObject(const std::string& field, const std::string& rule) {
  return {{"field", field}, {"rule", rule}};
}

json ErrorDocument(const std::string& field, const std::string& rule) {
  return {{"error", ErrorObject(field, rule)}};
}

std::string DumpJson(const json& value, int indent) {
  return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace foid
