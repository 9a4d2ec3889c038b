#include "json.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>

namespace phago {

// Recursive descent over the text; the first error stops it (the caller gets Discarded).
class JsonParser {
public:
  JsonParser(const char* p, const char* end) : p_(p), end_(end) {}

  bool document(Json& out) {
    // nlohmann skips a UTF-8 byte-order mark; a partial one is an error.
    if (p_ < end_ && uint8_t(*p_) == 0xEF) {
      if (end_ - p_ < 3 || uint8_t(p_[1]) != 0xBB || uint8_t(p_[2]) != 0xBF) return false;
      p_ += 3;
    }
    if (!value(out, 0)) return false;
    space();
    return p_ == end_;
  }

private:
  void space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }

  bool literal(const char* word) {
    const size_t n = std::strlen(word);
    if (size_t(end_ - p_) < n || std::memcmp(p_, word, n) != 0) return false;
    p_ += n;
    return true;
  }

  bool value(Json& out, int depth) {
    space();
    if (p_ == end_) return false;
    switch (*p_) {
    case '{': return object(out, depth + 1);
    case '[': return array(out, depth + 1);
    case '"':
      out.type_ = Json::Type::String;
      return string(out.text_);
    case 't':
      out.type_ = Json::Type::Boolean;
      out.boolean_ = true;
      return literal("true");
    case 'f':
      out.type_ = Json::Type::Boolean;
      return literal("false");
    case 'n': return literal("null");
    default: return number(out);
    }
  }

  bool array(Json& out, int depth) {
    if (depth > Json::maxDepth) return false;
    out.type_ = Json::Type::Array;
    ++p_;
    space();
    if (p_ < end_ && *p_ == ']') return ++p_, true;
    for (;;) {
      out.items_.emplace_back();
      if (!value(out.items_.back(), depth)) return false;
      space();
      if (p_ == end_) return false;
      if (*p_ == ']') return ++p_, true;
      if (*p_++ != ',') return false;
    }
  }

  bool object(Json& out, int depth) {
    if (depth > Json::maxDepth) return false;
    out.type_ = Json::Type::Object;
    ++p_;
    space();
    std::vector<std::string> keys;
    std::vector<Json> values;
    if (p_ < end_ && *p_ == '}') {
      ++p_;
    } else {
      for (;;) {
        space();
        if (p_ == end_ || *p_ != '"') return false;
        keys.emplace_back();
        if (!string(keys.back())) return false;
        space();
        if (p_ == end_ || *p_++ != ':') return false;
        values.emplace_back();
        if (!value(values.back(), depth)) return false;
        space();
        if (p_ == end_) return false;
        if (*p_ == '}') {
          ++p_;
          break;
        }
        if (*p_++ != ',') return false;
      }
    }
    // Sorted keys, the last of equal keys kept (a std::map assigned in document order).
    std::vector<size_t> order(keys.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return keys[a] < keys[b]; });
    for (size_t i = 0; i < order.size(); ++i) {
      if (i + 1 < order.size() && keys[order[i]] == keys[order[i + 1]]) continue;
      out.keys_.push_back(std::move(keys[order[i]]));
      out.items_.push_back(std::move(values[order[i]]));
    }
    return true;
  }

  static bool hex4(const char* p, unsigned& v) {
    v = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = p[i];
      v <<= 4;
      if (c >= '0' && c <= '9') v |= unsigned(c - '0');
      else if (c >= 'a' && c <= 'f') v |= unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') v |= unsigned(c - 'A' + 10);
      else return false;
    }
    return true;
  }

  static void utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  // The bytes of one well-formed UTF-8 sequence starting at p_ (RFC 3629), else 0.
  size_t utf8Length() const {
    const auto at = [&](ptrdiff_t i, uint8_t lo, uint8_t hi) {
      return p_ + i < end_ && uint8_t(p_[i]) >= lo && uint8_t(p_[i]) <= hi;
    };
    const uint8_t c = uint8_t(*p_);
    if (c >= 0xC2 && c <= 0xDF) return at(1, 0x80, 0xBF) ? 2 : 0;
    if (c == 0xE0) return at(1, 0xA0, 0xBF) && at(2, 0x80, 0xBF) ? 3 : 0;
    if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) return at(1, 0x80, 0xBF) && at(2, 0x80, 0xBF) ? 3 : 0;
    if (c == 0xED) return at(1, 0x80, 0x9F) && at(2, 0x80, 0xBF) ? 3 : 0;
    if (c == 0xF0) return at(1, 0x90, 0xBF) && at(2, 0x80, 0xBF) && at(3, 0x80, 0xBF) ? 4 : 0;
    if (c >= 0xF1 && c <= 0xF3) return at(1, 0x80, 0xBF) && at(2, 0x80, 0xBF) && at(3, 0x80, 0xBF) ? 4 : 0;
    if (c == 0xF4) return at(1, 0x80, 0x8F) && at(2, 0x80, 0xBF) && at(3, 0x80, 0xBF) ? 4 : 0;
    return 0;
  }

  bool string(std::string& out) {
    ++p_; // the opening quote
    while (p_ < end_) {
      const uint8_t c = uint8_t(*p_);
      if (c == '"') return ++p_, true;
      if (c < 0x20) return false; // control characters must be escaped
      if (c == '\\') {
        if (++p_ == end_) return false;
        const char e = *p_++;
        switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = 0;
          if (end_ - p_ < 4 || !hex4(p_, cp)) return false;
          p_ += 4;
          if (cp >= 0xDC00 && cp <= 0xDFFF) return false; // a low surrogate first
          if (cp >= 0xD800 && cp <= 0xDBFF) {               // a high surrogate needs its low one
            unsigned lo = 0;
            if (end_ - p_ < 6 || p_[0] != '\\' || p_[1] != 'u' || !hex4(p_ + 2, lo) || lo < 0xDC00 || lo > 0xDFFF)
              return false;
            p_ += 6;
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          utf8(cp, out);
          break;
        }
        default: return false;
        }
      } else if (c < 0x80) {
        out += char(c);
        ++p_;
      } else {
        const size_t n = utf8Length();
        if (n == 0) return false;
        out.append(p_, n);
        p_ += n;
      }
    }
    return false; // no closing quote
  }

  bool number(Json& out) {
    const char* start = p_;
    const auto digit = [&] { return p_ < end_ && *p_ >= '0' && *p_ <= '9'; };
    bool integer = true;
    if (p_ < end_ && *p_ == '-') ++p_;
    if (!digit()) return false;
    if (*p_ == '0') ++p_;
    else
      while (digit()) ++p_;
    if (p_ < end_ && *p_ == '.') {
      integer = false;
      ++p_;
      if (!digit()) return false;
      while (digit()) ++p_;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      integer = false;
      ++p_;
      if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (!digit()) return false;
      while (digit()) ++p_;
    }
    // strtod and strtoll need a terminated copy; tokens are short.
    const std::string token(start, p_);
    if (integer) {
      errno = 0;
      char* stop = nullptr;
      if (token[0] == '-') {
        const long long v = std::strtoll(token.c_str(), &stop, 10);
        if (errno == 0) {
          out.type_ = Json::Type::Integer;
          out.integer_ = v;
          return true;
        }
      } else {
        const unsigned long long v = std::strtoull(token.c_str(), &stop, 10);
        if (errno == 0) {
          out.type_ = Json::Type::Unsigned;
          out.unsigned_ = v;
          return true;
        }
      }
    }
    // Fractions, exponents and integers too large for 64 bits are doubles; infinity is refused.
    out.type_ = Json::Type::Float;
    out.float_ = std::strtod(token.c_str(), nullptr);
    return std::isfinite(out.float_);
  }

  const char* p_;
  const char* end_;
};

Json Json::parse(const char* text, size_t length) {
  Json out;
  JsonParser parser(text, text + length);
  if (!text || !parser.document(out)) {
    out = Json();
    out.type_ = Type::Discarded;
  }
  return out;
}

const Json& Json::null() {
  static const Json n;
  return n;
}

const Json* Json::find(const char* key) const {
  if (type_ != Type::Object) return nullptr;
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), key, [](const std::string& k, const char* s) { return k < s; });
  return it != keys_.end() && *it == key ? &items_[size_t(it - keys_.begin())] : nullptr;
}

const Json& Json::operator[](const char* key) const {
  const Json* v = find(key);
  return v ? *v : null();
}

} // namespace phago
