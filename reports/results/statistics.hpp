#pragma once
// The one median and nearest-rank percentile of the tree (issue 12: the protocols, the gate, the
// report and a micro benchmark each had their own). The first piece of the results module that
// bench/ and reports/ share: the standard library only. Non-finite values are left out.
#include <vector>

namespace bathbench::results {

/// Median of the finite values (the mean of the two middle ones for an even count), NaN for none.
double finite_median(std::vector<double> values);
/// Nearest-rank percentile (share 0..1: the ceil(share * n)-th smallest, at least the first) of
/// the finite values, NaN for none.
double finite_percentile(std::vector<double> values, double share);

}  // namespace bathbench::results
