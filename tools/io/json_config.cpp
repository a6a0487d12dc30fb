#include "json_config.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace repose::cli {

namespace {

const char* kindName(const nlohmann::json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "true or false";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

bool sameKind(const nlohmann::json& a, const nlohmann::json& b) {
  return (a.is_number() && b.is_number()) || (a.is_string() && b.is_string()) || (a.is_boolean() && b.is_boolean()) ||
         (a.is_array() && b.is_array()) || (a.is_object() && b.is_object());
}

// `Error` is the exception a mistake in `user` is reported as.
template <class Error>
void overlayInto(nlohmann::json& target, const nlohmann::json& defaults, const nlohmann::json& user,
                 const std::string& pointer, const std::string& origin) {
  for (const auto& [key, value] : user.items()) {
    const std::string here = pointer + "/" + key;
    if (!defaults.contains(key)) {
      std::string known;
      for (const auto& [k, v] : defaults.items()) known += (known.empty() ? "" : ", ") + k;
      throw Error(origin + ": unknown key " + here + " (known here: " + known + ")");
    }
    const auto& def = defaults.at(key);
    // A null default takes a value of any kind.
    if (!def.is_null() && !sameKind(def, value))
      throw Error(origin + ": " + here + " must be " + kindName(def) + ", got " + value.dump());
    if (def.is_object()) {
      overlayInto<Error>(target[key], def, value, here, origin);
    } else {
      target[key] = value;
    }
  }
}

std::string toPointer(const std::string& key) {
  if (!key.empty() && key.front() == '/') return key;
  std::string p = "/" + key;
  for (char& c : p)
    if (c == '.') c = '/';
  return p;
}

// A SAX pass that builds nothing and keeps the first error: nlohmann's DOM parser throws a
// number out of range without the byte where it stands.
struct JsonErrorLocator : nlohmann::json_sax<nlohmann::json> {
  using json = nlohmann::json;
  std::size_t byte = 0;
  int id = 0;
  std::string token;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(json::number_integer_t) override { return true; }
  bool number_unsigned(json::number_unsigned_t) override { return true; }
  bool number_float(json::number_float_t, const json::string_t&) override { return true; }
  bool string(json::string_t&) override { return true; }
  bool binary(json::binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(json::string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& lastToken, const json::exception& e) override {
    byte = position;
    id = e.id;
    token = lastToken;
    return false;
  }
};

// "not valid JSON (byte 17)", or with the reason where it is not the syntax.
std::string describeJsonError(const std::string& text) {
  JsonErrorLocator where;
  nlohmann::json::sax_parse(text, &where);
  std::string what = "not valid JSON (byte " + std::to_string(where.byte);
  if (where.id == 406) what += ": the number " + where.token + " is out of range";
  return what + ")";
}

}  // namespace

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw std::runtime_error(file.string() + ": is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(file.string() + ": cannot be read");
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(file.string() + ": " + describeJsonError(text.str()));
  }
}

nlohmann::json overlayConfig(const nlohmann::json& defaults, const nlohmann::json& user, const std::string& origin) {
  if (!user.is_object()) throw std::runtime_error(origin + ": the top level must be a JSON object");
  nlohmann::json merged = defaults;
  overlayInto<std::runtime_error>(merged, defaults, user, "", origin);
  return merged;
}

nlohmann::json applyOverrides(const nlohmann::json& defaults, const nlohmann::json& config,
                              const std::vector<std::string>& assignments) {
  nlohmann::json out = config;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw OverrideError("--set '" + a + "': expected key=value");
    const std::string pointer = toPointer(a.substr(0, eq));
    const std::string text = a.substr(eq + 1);
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;
    // Build a nested object for the one key, then overlay it with the usual checks.
    nlohmann::json patch;
    try {
      patch[nlohmann::json::json_pointer(pointer)] = value;
    } catch (const nlohmann::json::exception&) {
      throw OverrideError("--set '" + a + "': '" + pointer + "' is not a valid key");
    }
    overlayInto<OverrideError>(out, defaults, patch, "", "--set " + a.substr(0, eq));
  }
  return out;
}

void requireKnownKeys(const nlohmann::json& object, const nlohmann::json::json_pointer& where,
                      std::initializer_list<const char*> allowed, const std::filesystem::path& file) {
  const std::string at = where.empty() ? std::string("the top level") : where.to_string();
  if (!object.is_object()) throw std::runtime_error(file.string() + ": " + at + " must be an object");
  for (const auto& item : object.items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw std::runtime_error(file.string() + ": unknown key " + (where / key).to_string() + " (allowed: " + list + ")");
  }
}

}  // namespace repose::cli
