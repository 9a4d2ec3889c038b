// A small JSON document (RFC 8259) for the scene and quality readers, in place of nlohmann/json
// (12 % of the wasm's code). It accepts exactly what nlohmann::json::parse accepted (a leading
// UTF-8 byte-order mark, strict numbers, valid UTF-8 strings, nothing after the value; numbers
// read by strtod as before, so every value keeps its bits; only a NUL byte, where nlohmann stopped
// reading, is an error here) and keeps its object semantics: keys in
// sorted order, a repeated key holds its last value. The reading API is the subset of nlohmann's
// that the readers use, so their code reads the same.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace phago {

class Json {
public:
  enum class Type : uint8_t { Null, Boolean, Integer, Unsigned, Float, String, Array, Object, Discarded };

  // Deeper documents are refused (the parser recurses); scenes are capped far lower before parsing.
  static constexpr int maxDepth = 512;

  // The document, or a value of type Discarded when the text is not valid JSON.
  static Json parse(const char* text, size_t length);

  Type type() const { return type_; }
  bool is_discarded() const { return type_ == Type::Discarded; }
  bool is_null() const { return type_ == Type::Null; }
  bool is_boolean() const { return type_ == Type::Boolean; }
  bool is_number() const { return type_ == Type::Integer || type_ == Type::Unsigned || type_ == Type::Float; }
  bool is_number_integer() const { return type_ == Type::Integer || type_ == Type::Unsigned; }
  bool is_number_float() const { return type_ == Type::Float; }
  bool is_string() const { return type_ == Type::String; }
  bool is_array() const { return type_ == Type::Array; }
  bool is_object() const { return type_ == Type::Object; }

  // Elements of an array, members of an object, else 0.
  size_t size() const { return items_.size(); }
  bool contains(const char* key) const { return find(key) != nullptr; }
  // A missing key or index reads as null.
  const Json& operator[](const char* key) const;
  template <typename I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  const Json& operator[](I index) const {
    if constexpr (std::is_signed_v<I>)
      if (index < 0) return null();
    return size_t(index) < items_.size() ? items_[size_t(index)] : null();
  }

  // Numbers convert as nlohmann's get<T>() does (static_cast from the stored type); a boolean
  // reads as 0 or 1, anything else as 0.
  template <typename T>
  T get() const {
    if constexpr (std::is_same_v<T, std::string>) {
      return text_;
    } else {
      static_assert(std::is_arithmetic_v<T>, "Json::get reads numbers, booleans and strings");
      switch (type_) {
      case Type::Boolean: return static_cast<T>(boolean_);
      case Type::Integer: return static_cast<T>(integer_);
      case Type::Unsigned: return static_cast<T>(unsigned_);
      case Type::Float: return static_cast<T>(float_);
      default: return T{};
      }
    }
  }
  template <typename T>
  const std::string& get_ref() const {
    static_assert(std::is_same_v<T, const std::string&>, "Json::get_ref reads strings");
    return text_;
  }

  // True for a string equal to `s` (the readers compare enumerations this way).
  bool operator==(const char* s) const { return type_ == Type::String && text_ == s; }
  bool operator!=(const char* s) const { return !(*this == s); }

  // Iteration visits an array's elements or an object's values in key order; key() names the member.
  class Iterator {
  public:
    Iterator(const Json* parent, size_t i) : parent_(parent), i_(i) {}
    const Json& operator*() const { return parent_->items_[i_]; }
    const Json* operator->() const { return &parent_->items_[i_]; }
    const Json& value() const { return parent_->items_[i_]; }
    const std::string& key() const { return parent_->keys_[i_]; }
    Iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const Iterator& o) const { return i_ == o.i_; }
    bool operator!=(const Iterator& o) const { return i_ != o.i_; }

  private:
    const Json* parent_;
    size_t i_;
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, items_.size()}; }

private:
  friend class JsonParser;
  static const Json& null();
  const Json* find(const char* key) const;

  Type type_ = Type::Null;
  bool boolean_ = false;
  int64_t integer_ = 0;
  uint64_t unsigned_ = 0;
  double float_ = 0;
  std::string text_;               // a string's bytes (UTF-8, escapes resolved)
  std::vector<Json> items_;        // an array's elements or an object's values
  std::vector<std::string> keys_;  // an object's keys, sorted, each once
};

} // namespace phago
