#include "campaign/fit_sweeps.h"

#include <algorithm>
#include <map>
#include <set>

namespace sid {

namespace {

std::string value_of(const RunPoint& p, const std::string& key) {
  for (const Assignment& a : p)
    if (a.key == key) return a.value;
  return "";  // not assigned: the base file's value
}

// Per run of the block, the number of the key's value in first-seen order: keys with equal signatures
// change in step.
std::vector<int> signature(const std::vector<const SweepRun*>& runs, const std::string& key) {
  std::map<std::string, int> ids;
  std::vector<int> s;
  for (const SweepRun* r : runs)
    s.push_back(ids.try_emplace(value_of(r->point, key), ids.size()).first->second);
  return s;
}

void group_block(const std::vector<SweepRun>& all, const std::vector<int>& idx, int block,
                 std::vector<SweepGroup>& out) {
  std::vector<const SweepRun*> runs;
  for (int i : idx) runs.push_back(&all[i]);
  std::vector<std::string> keys;
  for (const SweepRun* r : runs)
    for (const Assignment& a : r->point)
      if (std::find(keys.begin(), keys.end(), a.key) == keys.end()) keys.push_back(a.key);
  std::vector<std::vector<std::string>> factors;  // lockstep keys, the first names the factor
  std::vector<std::vector<int>> sigs;
  std::vector<std::string> constant;
  for (const std::string& k : keys) {
    const std::vector<int> s = signature(runs, k);
    if (*std::max_element(s.begin(), s.end()) == 0) {
      constant.push_back(k);
      continue;
    }
    const auto it = std::find(sigs.begin(), sigs.end(), s);
    if (it == sigs.end()) {
      sigs.push_back(s), factors.push_back({k});
    } else {
      factors[it - sigs.begin()].push_back(k);
    }
  }
  for (std::size_t f = 0; f < factors.size(); ++f) {
    // Runs that share the other factors' values, in first-seen order of those values.
    std::vector<std::pair<std::vector<int>, std::vector<int>>> buckets;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (value_of(runs[r]->point, factors[f][0]).empty()) continue;
      std::vector<int> others;
      for (std::size_t g = 0; g < factors.size(); ++g)
        if (g != f) others.push_back(sigs[g][r]);
      auto it =
          std::find_if(buckets.begin(), buckets.end(), [&](const auto& b) { return b.first == others; });
      if (it == buckets.end()) it = buckets.insert(buckets.end(), {others, {}});
      it->second.push_back(static_cast<int>(r));
    }
    for (const auto& [others, members] : buckets) {
      std::set<int> values;
      for (int r : members) values.insert(sigs[f][r]);
      if (values.size() < 2) continue;
      SweepGroup g;
      g.block = block, g.key = factors[f][0];
      g.covaried.assign(factors[f].begin() + 1, factors[f].end());
      const RunPoint& first = runs[members.front()]->point;
      for (const std::string& k : keys)
        if (std::find(factors[f].begin(), factors[f].end(), k) == factors[f].end())
          if (const std::string v = value_of(first, k); !v.empty()) g.fixed.push_back({k, v});
      for (int r : members) g.runs.push_back(idx[r]);
      out.push_back(std::move(g));
    }
  }
}

}  // namespace

std::vector<SweepGroup> group_sweeps(const std::vector<SweepRun>& runs) {
  std::vector<int> blocks;  // in first-seen order
  for (const SweepRun& r : runs)
    if (std::find(blocks.begin(), blocks.end(), r.block) == blocks.end()) blocks.push_back(r.block);
  std::vector<SweepGroup> out;
  for (int b : blocks) {
    std::vector<int> idx;
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (runs[i].block == b) idx.push_back(static_cast<int>(i));
    group_block(runs, idx, b, out);
  }
  return out;
}

std::string sweep_label(const SweepGroup& g) {
  std::string s = g.key;
  for (const std::string& k : g.covaried) s += " + " + k;
  for (std::size_t i = 0; i < g.fixed.size(); ++i)
    s += (i ? ", " : " at ") + g.fixed[i].key + "=" + g.fixed[i].value;
  return s;
}

}  // namespace sid
