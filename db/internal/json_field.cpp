#include "db/internal/json_field.hpp"

#include <algorithm>
#include <cmath>

namespace autocolor::db::internal {
namespace {

std::string type_name(const nlohmann::json& value) {
  if (value.is_number_integer() || value.is_number_unsigned()) return "an integer";
  if (value.is_number_float()) return "a number";
  return std::string("a ") + value.type_name();
}

}  // namespace

void JsonField::expect_type(nlohmann::json::value_t type, const char* expected) const {
  if (value_->type() != type) fail(std::string("expected ") + expected + ", got " + type_name(*value_));
}

void JsonField::expect_object(std::initializer_list<std::string_view> required,
                              std::initializer_list<std::string_view> optional) const {
  expect_type(nlohmann::json::value_t::object, "an object");
  for (std::string_view key : required)
    if (!value_->contains(key)) fail("missing field \"" + std::string(key) + "\"");
  for (const auto& [key, unused] : value_->items()) {
    const auto known = [&](std::string_view k) { return k == key; };
    if (std::none_of(required.begin(), required.end(), known) && std::none_of(optional.begin(), optional.end(), known))
      fail("unknown field \"" + key + "\"");
  }
}

JsonField JsonField::operator[](std::string_view key) const {
  return JsonField(value_->at(std::string(key)), path_ + "." + std::string(key));
}

std::vector<JsonField> JsonField::array(std::size_t min_size, std::size_t max_size) const {
  expect_type(nlohmann::json::value_t::array, "an array");
  if (value_->size() < min_size || value_->size() > max_size)
    fail("holds " + std::to_string(value_->size()) + " entries, expected " + std::to_string(min_size) + ".." +
         std::to_string(max_size));
  std::vector<JsonField> entries;
  for (std::size_t i = 0; i < value_->size(); ++i)
    entries.emplace_back((*value_)[i], path_ + "[" + std::to_string(i) + "]");
  return entries;
}

const std::string& JsonField::string(std::size_t max_length) const {
  expect_type(nlohmann::json::value_t::string, "a string");
  const auto& text = value_->get_ref<const std::string&>();
  if (text.size() > max_length)
    fail("a string of " + std::to_string(text.size()) + " bytes, at most " + std::to_string(max_length) + " allowed");
  return text;
}

double JsonField::finite_number() const {
  if (!value_->is_number()) fail("expected a number, got " + type_name(*value_));
  const double number = value_->get<double>();
  if (!std::isfinite(number)) fail("expected a finite number");
  return number;
}

double JsonField::non_negative_number() const {
  const double number = finite_number();
  if (number < 0) fail("expected a number >= 0, got " + value_->dump());
  return number;
}

std::int64_t JsonField::integer(std::int64_t min, std::int64_t max) const {
  if (!value_->is_number_integer()) fail("expected an integer, got " + type_name(*value_));
  if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(max))
    fail("integer " + value_->dump() + " out of range " + std::to_string(min) + ".." + std::to_string(max));
  const auto number = value_->get<std::int64_t>();
  if (number < min || number > max)
    fail("integer " + std::to_string(number) + " out of range " + std::to_string(min) + ".." + std::to_string(max));
  return number;
}

Bytes JsonField::base64(std::size_t max_text_length) const {
  try {
    return base64_decode(string(max_text_length));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

}  // namespace autocolor::db::internal
