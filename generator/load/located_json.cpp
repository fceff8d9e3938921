#include "load/located_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <unordered_set>
#include <utility>

#include "common/printable.h"

namespace phongc::load {
namespace {

using nlohmann::json;

// Reads the text for nlohmann and publishes how many bytes it has consumed:
// at each SAX event that is the end of the token just read (one byte more
// after a number, whose end the lexer finds by reading past it).
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* position, const char* begin, std::size_t* consumed)
      : position_(position), begin_(begin), consumed_(consumed) {}

  reference operator*() const { return *position_; }
  CountingIterator& operator++() {
    ++position_;
    *consumed_ = static_cast<std::size_t>(position_ - begin_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& other) const { return position_ == other.position_; }

 private:
  const char* position_;
  const char* begin_;
  std::size_t* consumed_;
};

bool is_whitespace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_separator(char c) { return is_whitespace(c) || c == ',' || c == ':'; }
bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

// nlohmann's explanation without "[json.exception.parse_error.101] parse error
// at line 1, column 5: ", whose position the diagnostic already gives.
std::string explanation(const nlohmann::detail::exception& e) {
  std::string_view what = e.what();
  if (auto bracket = what.find("] "); what.starts_with("[json.exception.") && bracket != what.npos)
    what.remove_prefix(bracket + 2);
  if (auto colon = what.find(": "); what.starts_with("parse error") && colon != what.npos)
    what.remove_prefix(colon + 2);
  return printable(what);
}

// Builds the DOM as nlohmann's own json_sax_dom_parser does, and records
// where each value and key starts. A token's start is found by skipping, from
// the end of the previous token, the bytes that are no token of their own:
// whitespace, ',' and ':'.
class Handler {
 public:
  Handler(std::string_view text, const std::size_t& consumed, LocatedJson& out)
      : text_(text), consumed_(consumed), out_(out) {
    // The lexer skips a UTF-8 byte order mark without reporting it.
    if (text_.starts_with("\xEF\xBB\xBF")) end_ = 3;
  }

  bool null() { return scalar(nullptr); }
  bool boolean(bool value) { return scalar(value); }
  bool number_integer(json::number_integer_t value) { return number(value); }
  bool number_unsigned(json::number_unsigned_t value) { return number(value); }
  bool number_float(json::number_float_t value, const std::string& /*text*/) { return number(value); }
  bool string(std::string& value) { return scalar(std::move(value)); }
  bool binary(json::binary_t& /*value*/) { return false; }  // JSON text has no binary values.

  bool start_object(std::size_t /*elements*/) { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(std::string& name) {
    std::size_t start = token_start();
    end_ = consumed_;
    Frame& frame = stack_.back();
    frame.member_pointer = pointer_child(frame.pointer, name);
    frame.keep_member = frame.keys.insert(name).second;
    if (!frame.keep_member) {
      out_.errors.push_back({start, make<diag::DuplicateKey>(printable(name)).about(frame.member_pointer)});
    } else if (frame.value != nullptr) {
      out_.key_offsets.emplace(frame.member_pointer, start);
    }
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406) {  // A number beyond double's range, which strtod made infinite.
      std::size_t start = token_start();
      out_.errors.push_back(
          {start,
           make<diag::NumberOutOfRange>(printable(token), std::numeric_limits<double>::max()).about(next_pointer())});
      return false;
    }
    // `position` counts the bytes read, the offending one included (an
    // attempted read at the end of the text counts too). When the lexer
    // accepted a token the parser did not expect, that count ends the token,
    // but a reader looks for where it begins. Only the lexer's own errors
    // quote the text ("last read"), so only they can contain the user's words.
    bool lexer_error = std::string_view(e.what()).find("; last read: '") != std::string_view::npos;
    std::size_t offset =
        lexer_error ? std::min(position > 0 ? position - 1 : 0, text_.size()) : unexpected_token_start(position);
    out_.errors.push_back({offset, make<diag::InvalidJson>(explanation(e))});
    return false;
  }

 private:
  struct Frame {
    Frame(json* value, std::string pointer, bool array) : value(value), pointer(std::move(pointer)), array(array) {}

    json* value;  // Null inside a value that is not kept (a duplicate key's).
    std::string pointer;
    bool array;
    std::size_t next_index = 0;
    std::string key;
    std::string member_pointer;
    bool keep_member = true;
    std::unordered_set<std::string> keys;
  };

  std::size_t token_start() {
    while (end_ < text_.size() && is_separator(text_[end_])) ++end_;
    return end_;
  }

  // The start of the token ending at or after `position`. Every token after
  // the last SAX event was accepted by the lexer, so each is found by its
  // first byte alone.
  std::size_t unexpected_token_start(std::size_t position) const {
    std::size_t i = end_;
    while (true) {
      while (i < text_.size() && is_whitespace(text_[i])) ++i;
      if (i >= text_.size()) return text_.size();
      std::size_t end = well_formed_token_end(i);
      if (end >= position) return i;
      i = end;
    }
  }

  std::size_t well_formed_token_end(std::size_t i) const {
    char c = text_[i];
    if (c == '"') {
      for (++i; i < text_.size() && text_[i] != '"'; ++i)
        if (text_[i] == '\\') ++i;
      return std::min(i + 1, text_.size());
    }
    if (is_number_char(c)) {
      while (i < text_.size() && is_number_char(text_[i])) ++i;
      return i;
    }
    if (c == 'f') return i + 5;              // false
    if (c == 't' || c == 'n') return i + 4;  // true, null
    return i + 1;
  }

  std::string next_pointer() const {
    if (stack_.empty()) return "";
    const Frame& frame = stack_.back();
    return frame.array ? pointer_child(frame.pointer, frame.next_index) : frame.member_pointer;
  }

  // Adds `value` where the parser is, returning it, or null when not kept.
  json* place(std::size_t start, const std::string& pointer, json value) {
    if (stack_.empty()) {
      out_.value_offsets.emplace(pointer, start);
      out_.root = std::move(value);
      return &out_.root;
    }
    Frame& frame = stack_.back();
    if (frame.array) ++frame.next_index;
    if (frame.value == nullptr || !frame.keep_member) return nullptr;
    out_.value_offsets.emplace(pointer, start);
    if (frame.array) {
      frame.value->push_back(std::move(value));
      return &frame.value->back();
    }
    json& member = (*frame.value)[frame.key];
    member = std::move(value);
    return &member;
  }

  template <class T>
  bool scalar(T&& value) {
    std::size_t start = token_start();
    end_ = consumed_;
    place(start, next_pointer(), json(std::forward<T>(value)));
    return true;
  }

  template <class T>
  bool number(T value) {
    std::size_t start = token_start();
    end_ = start;
    while (end_ < text_.size() && is_number_char(text_[end_])) ++end_;
    place(start, next_pointer(), json(value));
    return true;
  }

  bool open(json container) {
    std::size_t start = token_start();
    end_ = consumed_;
    std::string pointer = next_pointer();
    if (stack_.size() >= kMaxDepth) {
      out_.errors.push_back({start, make<diag::TooDeep>(kMaxDepth).about(pointer)});
      return false;
    }
    bool array = container.is_array();
    json* value = place(start, pointer, std::move(container));
    stack_.emplace_back(value, std::move(pointer), array);
    return true;
  }

  bool close() {
    token_start();
    end_ = consumed_;
    stack_.pop_back();
    return true;
  }

  std::string_view text_;
  const std::size_t& consumed_;
  LocatedJson& out_;
  std::size_t end_ = 0;  // End of the last token seen.
  std::vector<Frame> stack_;
};

std::string escape_key(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace

std::string pointer_child(const std::string& pointer, std::string_view key) { return pointer + "/" + escape_key(key); }
std::string pointer_child(const std::string& pointer, std::size_t index) {
  return fmt::format("{}/{}", pointer, index);
}

LocatedJson parse_located(std::string_view text) {
  LocatedJson out;
  // nlohmann's lexer takes a NUL byte for the end of the input, so the text
  // after one would be dropped without a word: refuse it where it stands.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    out.errors.push_back({nul, make<diag::NulByte>()});
    return out;
  }
  std::size_t consumed = 0;
  Handler handler(text, consumed, out);
  CountingIterator begin(text.data(), text.data(), &consumed);
  CountingIterator end(text.data() + text.size(), text.data(), &consumed);
  out.complete = json::sax_parse(begin, end, &handler);
  return out;
}

}  // namespace phongc::load
