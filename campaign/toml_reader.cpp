#include "campaign/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/common/format.hpp>
#include <gfo/common/suggest.hpp>

namespace gfo::campaign {

namespace {

std::string type_name(const toml::node& node) {
  std::ostringstream out;
  out << node.type();
  return out.str();
}

std::string article(const std::string& noun) {
  return (std::string("aeiou").find(noun.front()) != std::string::npos ? "an " : "a ") + noun;
}

}  // namespace

void Reader::fail(const toml::source_region& where, const std::string& what) const {
  throw CampaignFileError(source_ + ":" + std::to_string(where.begin.line) + ": " + what);
}

void Reader::fail(const toml::node& node, const std::string& what) const {
  fail(node.source(), what);
}

void Reader::fail_at_start(const std::string& what) const {
  fail(toml::source_region{{1, 1}, {1, 1}, {}}, what);
}

void Reader::wrong_type(const toml::node& node, const std::string& key,
                        const std::string& expected) const {
  fail(node, "'" + key + "' is " + article(type_name(node)) + " (" + describe(node) +
                 "); expected " + expected);
}

std::int64_t Reader::integer(const toml::node& node, const std::string& key,
                             const WholeSetting& setting) const {
  const auto value = node.value_exact<std::int64_t>();
  if (!value) wrong_type(node, key, setting.expected);
  if (!allowed(setting, *value))
    fail(node, "'" + key + "' is " + std::to_string(*value) + "; expected " + setting.expected);
  return *value;
}

double Reader::number(const toml::node& node, const std::string& key,
                      const std::string& expected) const {
  std::optional<double> value;
  if (node.is_integer()) value = static_cast<double>(*node.value_exact<std::int64_t>());
  if (node.is_floating_point()) value = *node.value_exact<double>();
  if (!value) wrong_type(node, key, expected);
  if (!std::isfinite(*value))
    fail(node, "'" + key + "' is " + describe(node) + "; expected " + expected);
  // -0.0 reads as +0: a file writes zero as "0", which TOML reads as the integer 0, so a
  // negative zero would not read back to itself (and no setting tells the two apart).
  return *value == 0 ? 0.0 : *value;
}

std::string Reader::string(const toml::node& node, const std::string& key) const {
  const auto value = node.value_exact<std::string>();
  if (!value) wrong_type(node, key, "a string");
  return *value;
}

std::string Reader::name(const toml::node& node, const std::string& key) const {
  std::string value = string(node, key);
  if (const auto found = control_character(value))
    fail(node, "'" + key + "' contains the control character " + *found + " (\"" +
                   printable(value) + "\"); expected printable text");
  return value;
}

const toml::array& Reader::nonempty_array(const toml::node& node, const std::string& key,
                                          const std::string& expected) const {
  const toml::array* array = node.as_array();
  if (array == nullptr) wrong_type(node, key, expected);
  if (array->empty()) fail(node, "'" + key + "' is an empty list; expected " + expected);
  return *array;
}

std::string Reader::option_text(const toml::node& node, const std::string& key) const {
  if (const auto text = node.value_exact<std::string>()) return *text;
  if (const auto whole = node.value_exact<std::int64_t>()) return std::to_string(*whole);
  if (const auto real = node.value_exact<double>()) return format_real(*real);
  if (const auto flag = node.value_exact<bool>()) return *flag ? "true" : "false";
  wrong_type(node, key, "a string, number or boolean");
}

std::string Reader::printable(std::string_view text) {
  std::string shown;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned>(byte));
      shown += escape;
    } else {
      shown += c;
    }
  }
  return shown.size() > 60 ? shown.substr(0, 57) + "..." : shown;
}

std::string Reader::describe(const toml::node& node) {
  std::ostringstream out;
  node.visit([&](const auto& value) { out << value; });
  std::string text = out.str();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

Section::Section(const Reader& reader, const toml::table& table, const std::vector<KnownKey>& keys,
                 std::string prefix)
    : reader_(reader), table_(table), keys_(keys), prefix_(std::move(prefix)) {}

void Section::refuse_unknown_keys() const {
  std::vector<std::string> names;
  for (const auto& key : keys_)
    names.push_back(key.name);
  for (const auto& [key, value] : table_)
    if (std::find(names.begin(), names.end(), key.str()) == names.end())
      reader_.fail(key.source(),
                   "unknown key '" + prefix_ + std::string(key.str()) +
                       "'; closest keys: " + join_alternatives(closest_matches(key.str(), names)));
}

const toml::node* Section::get(std::string_view key) const {
  return table_.get(known(key).name);
}

const std::string& Section::expected(std::string_view key) const {
  return known(key).expected;
}

const KnownKey& Section::known(std::string_view key) const {
  const auto found = std::find_if(keys_.begin(), keys_.end(),
                                  [&](const KnownKey& known) { return known.name == key; });
  // Every key the reader asks for is in its section's table: a key missing there is a mistake
  // in this file, not in the campaign file.
  if (found == keys_.end())
    throw std::logic_error("campaign file: no known key '" + std::string(key) + "'");
  return *found;
}

}  // namespace gfo::campaign
