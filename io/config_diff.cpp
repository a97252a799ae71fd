#include "io/config_diff.h"

#include <toml++/toml.h>

#include <charconv>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sid {

namespace {

using Flat = std::map<std::string, std::string>;

// A value as TOML text, numbers in their shortest exact form (0.8, not 0.80000000000000004).
std::string value_text(const toml::node& n) {
  if (const auto* d = n.as_floating_point()) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, d->get());
    return std::string(buf, r.ptr);
  }
  if (const toml::array* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + value_text(*a->get(i));
    return s + "]";
  }
  std::ostringstream s;
  n.visit([&s](const auto& v) { s << v; });
  return s.str();
}

void flatten(const toml::node& n, const std::string& path, Flat& out) {
  if (const toml::table* t = n.as_table()) {
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      flatten(v, path.empty() ? key : path + "." + key, out);
    }
  } else if (const toml::array* a = n.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i)
      flatten(*a->get(i), path + "[" + std::to_string(i) + "]", out);
  } else {
    out[path] = value_text(n);
  }
}

Flat parse_flat(const std::string& text, const char* which) {
  try {
    Flat f;
    flatten(toml::parse(text), "", f);
    return f;
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(std::string(which) +
                                " configuration does not parse: " + std::string(e.description()));
  }
}

}  // namespace

std::vector<ConfigChange> diff_config_text(const std::string& before, const std::string& after) {
  const Flat a = parse_flat(before, "the first"), b = parse_flat(after, "the second");
  std::vector<ConfigChange> out;
  auto ia = a.begin();
  auto ib = b.begin();
  while (ia != a.end() || ib != b.end()) {  // a merge of the two sorted key lists
    if (ib == b.end() || (ia != a.end() && ia->first < ib->first)) {
      out.push_back({ia->first, ia->second, "(absent)"});
      ++ia;
    } else if (ia == a.end() || ib->first < ia->first) {
      out.push_back({ib->first, "(absent)", ib->second});
      ++ib;
    } else {
      if (ia->second != ib->second) out.push_back({ia->first, ia->second, ib->second});
      ++ia, ++ib;
    }
  }
  return out;
}

}  // namespace sid
