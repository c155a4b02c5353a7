#pragma once
// Reading an untrusted JSON document field by field: every check that fails throws ImportError naming the
// field's path and what was expected.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/exchange.hpp"
#include "db/internal/codec.hpp"

namespace autocolor::db::internal {

class JsonField {
 public:
  JsonField(const nlohmann::json& value, std::string path) : value_(&value), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const nlohmann::json& value() const { return *value_; }
  [[noreturn]] void fail(const std::string& what) const { throw ImportError(path_, what); }

  // An object with all `required` keys, any of `optional`, and no others.
  void expect_object(std::initializer_list<std::string_view> required,
                     std::initializer_list<std::string_view> optional = {}) const;
  bool has(std::string_view key) const { return value_->contains(key); }
  JsonField operator[](std::string_view key) const;  // after expect_object

  std::vector<JsonField> array(std::size_t min_size, std::size_t max_size) const;
  const std::string& string(std::size_t max_length) const;
  double finite_number() const;
  double non_negative_number() const;
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  Bytes base64(std::size_t max_text_length) const;

 private:
  void expect_type(nlohmann::json::value_t type, const char* expected) const;

  const nlohmann::json* value_;
  std::string path_;
};

}  // namespace autocolor::db::internal
