#pragma once
// Which bed each run of a campaign starts from, and which beds must be made (poured, or re-settled from a
// poured bed), sharing a bed between all runs that differ only in impact keys. Pure.
#include <functional>
#include <string>
#include <vector>

#include "campaign/sweep.h"

namespace sid {

// How a run with a new material gets its bed: re-settle the poured bed of its channel (the base pour, or the
// pour with its own [prepare] keys and radii, in the base material) with the material (the paper's
// pre-settled beds), or pour a new one with it. A new radius or [prepare] key always pours.
enum class Preparation { kResettle, kRepour };

struct BedPlan {
  std::string id;        // bed00, bed01, ...
  RunPoint assignments;  // the pour and material keys applied to the campaign's bed config
  int parent = -1;       // re-settled from this bed; -1: poured
};

struct RunPlan {
  std::string id;  // run000, ...
  RunPoint point;  // every swept key of this run
  int bed = 0;     // index into CampaignPlan::beds
};

struct CampaignPlan {
  std::vector<BedPlan> beds;  // a parent always before its children
  std::vector<RunPlan> runs;
};

// `same_as_base`: whether an assignment sets what the base bed config already has (its value or the
// default); such keys do not make a new bed (a density sweep's 2.5 g/cc runs on the pour itself).
CampaignPlan plan_campaign(const std::vector<RunPoint>& points, Preparation prep,
                           const std::function<bool(const Assignment&)>& same_as_base = {});

// The keys of a run point that apply to its bed config, or to its impact config.
RunPoint bed_assignments(const RunPoint& p);
RunPoint run_assignments(const RunPoint& p);

}  // namespace sid
