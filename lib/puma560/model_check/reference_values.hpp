// The published numbers the shipped model data file must reproduce, typed here by hand from
// the sources (never generated from the data file): the modified-DH table (thesis Table 1.1,
// SPEC.md), the Armstrong-Khatib-Burdick 1986 inertial and motor parameters as tabulated in
// Corke's Robotics Toolbox (mdl_puma560akb), friction (mdl_puma560), the joint limits
// (Wang & Chen 1991 shifted to these frames, see the data file's sources) and the torque
// limits. `puma check-dh` compares a data file against them entry by entry.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace puma {

// One numeric entry of a model data file, named by its key path in the file's own spelling
// ("joints[2].dh.a_prev_m"), in the file's units (angles in degrees).
struct DataEntry {
  std::string key;
  double value = 0;
};
using DataEntries = std::vector<DataEntry>;

// The reference entries, in file order.
const DataEntries& reference_entries();

// The origin named in reports: where the reference numbers come from.
std::string reference_description();

}  // namespace puma
