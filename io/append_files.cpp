#include "io/append_files.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <vector>

namespace sid {

namespace fs = std::filesystem;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The complete lines of `text` (each with its '\n'), as [begin, end) offsets.
std::vector<std::pair<std::size_t, std::size_t>> complete_lines(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> lines;
  std::size_t at = 0;
  for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back({at, nl});
  return lines;
}

bool parse_step(const std::string& text, std::size_t b, std::size_t e, std::uint64_t& out) {
  const auto r = std::from_chars(text.data() + b, text.data() + e, out);
  return r.ec == std::errc() && b < e;
}

// Rewrites `path` as its first `keep` bytes, or as `replacement` when given (tmp + rename: a kill during the
// cut leaves the old file whole).
void keep_prefix(const std::string& path, const std::string& text, std::size_t keep,
                 const std::string* replacement = nullptr) {
  const std::string tmp = path + ".cut";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (replacement)
      o << *replacement;
    else
      o.write(text.data(), static_cast<std::streamsize>(keep));
    if (!o) throw std::runtime_error(tmp + ": cannot write");
  }
  fs::rename(tmp, path);
}

}  // namespace

std::uint64_t cut_csv_after_step(const std::string& path, std::uint64_t step, const std::string& header) {
  const std::string text = fs::exists(path) ? read_all(path) : std::string();
  const auto lines = complete_lines(text);
  const std::string head = header.back() == '\n' ? header : header + "\n";
  if (lines.empty() || text.compare(0, head.size(), head) != 0) {
    keep_prefix(path, text, 0, &head);  // killed before the header reached the disk: start over
    return lines.size();
  }
  std::size_t keep = lines[0].second + 1, k = 1;
  for (; k < lines.size(); ++k) {
    const auto [b, e] = lines[k];
    const std::size_t comma = text.find(',', b);
    std::uint64_t s = 0;
    if (comma == std::string::npos || comma > e || !parse_step(text, b, comma, s) || s > step) break;
    keep = e + 1;
  }
  const std::uint64_t cut = lines.size() - k + (lines.back().second + 1 < text.size() ? 1 : 0);
  if (keep < text.size()) keep_prefix(path, text, keep);
  return cut;
}

std::uint64_t cut_dump_after_step(const std::string& path, std::uint64_t step) {
  if (!fs::exists(path)) return 0;
  const std::string text = read_all(path);
  const auto lines = complete_lines(text);
  auto line_is = [&](std::size_t k, const char* prefix) {
    return k < lines.size() &&
           text.compare(lines[k].first, std::char_traits<char>::length(prefix), prefix) == 0;
  };
  std::size_t keep = 0, k = 0;
  while (k < lines.size()) {
    // A frame: TIMESTEP, its value, NUMBER OF ATOMS, n, BOX BOUNDS + 3 lines, ATOMS header, n rows.
    std::uint64_t s = 0, n = 0;
    if (!line_is(k, "ITEM: TIMESTEP") || k + 3 >= lines.size()) break;
    if (!parse_step(text, lines[k + 1].first, lines[k + 1].second, s) || s > step ||
        !line_is(k + 2, "ITEM: NUMBER OF ATOMS") ||
        !parse_step(text, lines[k + 3].first, lines[k + 3].second, n) ||
        !line_is(k + 4, "ITEM: BOX BOUNDS") || !line_is(k + 8, "ITEM: ATOMS") || k + 8 + n >= lines.size())
      break;
    k += 9 + n;
    keep = lines[k - 1].second + 1;
  }
  // The frames from the first one not kept, a partial one at the end included.
  std::uint64_t cut = 0;
  for (std::size_t j = k; j < lines.size(); ++j) cut += line_is(j, "ITEM: TIMESTEP") ? 1 : 0;
  if (cut == 0 && keep < text.size()) cut = 1;  // a frame cut before its first line ended
  if (keep < text.size()) keep_prefix(path, text, keep);
  return cut;
}

}  // namespace sid
