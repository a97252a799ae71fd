#include "campaign/campaign_plan.h"

#include <algorithm>
#include <cstdio>

namespace sid {

namespace {

std::string numbered(const char* prefix, std::size_t k, std::size_t count) {
  const int width = count > 1000 ? 4 : (prefix[0] == 'b' ? 2 : 3);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%0*zu", prefix, width, k);
  return buf;
}

// The index of the bed with these assignments and parent, adding it if new.
int bed_index(std::vector<BedPlan>& beds, RunPoint a, int parent) {
  std::sort(a.begin(), a.end(), [](const Assignment& x, const Assignment& y) { return x.key < y.key; });
  for (std::size_t k = 0; k < beds.size(); ++k)
    if (beds[k].parent == parent && beds[k].assignments == a) return static_cast<int>(k);
  beds.push_back({"", std::move(a), parent});
  return static_cast<int>(beds.size()) - 1;
}

}  // namespace

RunPoint bed_assignments(const RunPoint& p) {
  RunPoint out;
  for (const Assignment& a : p)
    if (key_role(a.key) != KeyRole::kRun) out.push_back(a);
  return out;
}

RunPoint run_assignments(const RunPoint& p) {
  RunPoint out;  // everything but [prepare]: a new radius is also the run's (the piston strip is 2 R wide)
  for (const Assignment& a : p)
    if (a.key.rfind("prepare.", 0) != 0) out.push_back(a);
  return out;
}

CampaignPlan plan_campaign(const std::vector<RunPoint>& points, Preparation prep,
                           const std::function<bool(const Assignment&)>& same_as_base) {
  CampaignPlan plan;
  for (std::size_t r = 0; r < points.size(); ++r) {
    RunPoint b;
    for (const Assignment& a : bed_assignments(points[r]))
      if (!same_as_base || !same_as_base(a)) b.push_back(a);
    RunPoint pour;  // the keys that make the channel: a new pour
    for (const Assignment& a : b)
      if (key_role(a.key) == KeyRole::kPour) pour.push_back(a);
    int bed = 0;
    if (prep == Preparation::kRepour || pour.size() == b.size()) {
      bed = bed_index(plan.beds, b, -1);
    } else {  // the paper's pre-settled beds: the pour with the base material, re-settled with the new one
      const int parent = bed_index(plan.beds, pour, -1);
      bed = bed_index(plan.beds, b, parent);
    }
    plan.runs.push_back({numbered("run", r, points.size()), points[r], bed});
  }
  for (std::size_t k = 0; k < plan.beds.size(); ++k) plan.beds[k].id = numbered("bed", k, plan.beds.size());
  return plan;
}

}  // namespace sid
