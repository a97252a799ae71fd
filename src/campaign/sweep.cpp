#include "campaign/sweep.h"

#include <cstddef>

namespace sid {

namespace {

void check_lists(const SweepBlock& b) {
  std::size_t zip_len = 0;
  for (const auto& [key, values] : b.product)
    if (values.empty())
      throw SweepError("sweep at line " + std::to_string(b.line) + ": " + key + " has no values");
  for (const auto& [key, values] : b.zip) {
    if (values.empty())
      throw SweepError("sweep at line " + std::to_string(b.line) + ": " + key + " has no values");
    if (zip_len && values.size() != zip_len)
      throw SweepError("sweep at line " + std::to_string(b.line) + ": zip lists differ in length (" + key +
                       " has " + std::to_string(values.size()) + ", the first " + std::to_string(zip_len) +
                       ")");
    zip_len = values.size();
  }
}

void expand_block(const SweepBlock& b, std::vector<RunPoint>& out) {
  check_lists(b);
  const std::size_t zip_len = b.zip.empty() ? 1 : b.zip.front().second.size();
  std::size_t combos = zip_len;
  for (const auto& kv : b.product) combos *= kv.second.size();
  for (std::size_t c = 0; c < combos; ++c) {
    RunPoint p;
    std::size_t rest = c / zip_len;  // mixed-radix digits, the last product key fastest
    std::vector<std::size_t> digit(b.product.size());
    for (std::size_t k = b.product.size(); k-- > 0;) {
      digit[k] = rest % b.product[k].second.size();
      rest /= b.product[k].second.size();
    }
    for (std::size_t k = 0; k < b.product.size(); ++k)
      p.push_back({b.product[k].first, b.product[k].second[digit[k]]});
    for (const auto& [key, values] : b.zip) p.push_back({key, values[c % zip_len]});
    out.push_back(std::move(p));
  }
}

}  // namespace

std::vector<RunPoint> expand_sweeps(const std::vector<SweepBlock>& blocks) {
  std::vector<RunPoint> out;
  if (blocks.empty()) out.emplace_back();
  for (const SweepBlock& b : blocks) expand_block(b, out);
  return out;
}

std::vector<int> sweep_block_of_runs(const std::vector<SweepBlock>& blocks) {
  if (blocks.empty()) return {-1};
  std::vector<int> out;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    std::vector<RunPoint> runs;
    expand_block(blocks[k], runs);
    out.insert(out.end(), runs.size(), static_cast<int>(k));
  }
  return out;
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= key.size(); ++i)
    if (i == key.size() || key[i] == '.') {
      parts.push_back(key.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

KeyRole key_role(const std::string& key) {
  const std::vector<std::string> p = split_key(key);
  if (p.front() == "prepare") return KeyRole::kPour;
  // A new grain radius needs a new pour (the paper re-pours for R); other grain properties re-settle.
  if (p.front() == "species" && p.back() == "radius") return KeyRole::kPour;
  if (p.front() == "species" || p.front() == "interaction") return KeyRole::kMaterial;
  if (key == "domain.gravity") return KeyRole::kMaterial;
  return KeyRole::kRun;
}

}  // namespace sid
