// SPDX-License-Identifier: MIT
// A flat JSON object writer for summary.json and benchmark figures (DESIGN §6).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::launcher {

class JsonObject {
 public:
  JsonObject& add(std::string_view key, std::string_view value) { return raw(key, quote(value)); }
  JsonObject& add(std::string_view key, const char* value) { return raw(key, quote(value)); }
  JsonObject& add(std::string_view key, double value) {
    if (!std::isfinite(value)) return raw(key, "null");
    char text[40];
    std::snprintf(text, sizeof text, "%.10g", value);
    return raw(key, text);
  }
  JsonObject& add(std::string_view key, long long value) { return raw(key, std::to_string(value)); }
  JsonObject& add(std::string_view key, int value) { return raw(key, std::to_string(value)); }
  JsonObject& add(std::string_view key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonObject& add(std::string_view key, const JsonObject& value) { return raw(key, value.str()); }
  JsonObject& add(std::string_view key, const std::vector<JsonObject>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + values[i].str();
    return raw(key, text + "]");
  }
  JsonObject& add(std::string_view key, const std::vector<std::string>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + quote(values[i]);
    return raw(key, text + "]");
  }
  [[nodiscard]] std::string str() const { return "{" + body_ + "}"; }

  static std::string quote(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char esc[8];
            std::snprintf(esc, sizeof esc, "\\u%04x", c);
            out += esc;
          } else {
            out += c;
          }
      }
    }
    return out + "\"";
  }

 private:
  JsonObject& raw(std::string_view key, std::string_view value) {
    if (!body_.empty()) body_ += ", ";
    body_ += quote(key) + ": " + std::string(value);
    return *this;
  }
  std::string body_;
};

}  // namespace flightsim::launcher
