// The inconsistency coefficient, as scipy.cluster.hierarchy.inconsistent (SciPy 1.10,
// `_hierarchy.inconsistent`), computed the same way so that it agrees bit for bit:
// - the links of a merge are itself and, `depth` - 1 levels down, its non-singleton
//   descendants, summed in post-order (left subtree, right subtree, the merge itself);
// - mean = sum / count; std from the one-pass sums, (sum of squares - sum^2 / count) /
//   (count - 1), rooted only when positive (rounding can leave it slightly negative; then it
//   and the coefficient are 0). For one link SciPy's expression is d^2 - d^2 = 0 exactly.
// Matching the one-pass formula matters where every link has the same height: the std is then
// a rounding residue, and the coefficient (h - mean) / std is whatever that residue gives.
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tava/viewpoint/linkage.hpp"

namespace tava {

std::vector<Inconsistency> inconsistency(const Linkage& linkage, int depth) {
  check_linkage(linkage);
  if (depth < 1) throw std::invalid_argument("inconsistency: depth must be at least 1");
  const int n = static_cast<int>(linkage.size()) + 1;

  // A depth-limited post-order walk with an explicit stack (deep trees, any depth).
  struct Visit {
    int merge = 0;
    int level = 0;
    int children_done = 0;  // 0: none, 1: first, 2: both
  };
  std::vector<Visit> stack;
  std::vector<Inconsistency> result(linkage.size());
  for (int k = 0; k + 1 < n; ++k) {
    int count = 0;
    double sum = 0.0;
    double squares = 0.0;
    stack.assign(1, {k, 0, 0});
    while (!stack.empty()) {
      Visit& visit = stack.back();
      const Merge& merge = linkage[visit.merge];
      if (visit.level + 1 < depth && visit.children_done < 2) {
        const int child = visit.children_done++ == 0 ? merge.first : merge.second;
        if (child >= n) stack.push_back({child - n, visit.level + 1, 0});
        continue;
      }
      ++count;
      sum += merge.height;
      squares += merge.height * merge.height;
      stack.pop_back();
    }

    Inconsistency& row = result[k];
    row.count = count;
    row.mean = sum / count;
    const double variance = count < 2 ? 0.0 : (squares - sum * sum / count) / (count - 1);
    if (variance > 0.0) {
      row.std = std::sqrt(variance);
      row.coefficient = (linkage[k].height - row.mean) / row.std;
    }
  }
  return result;
}

}  // namespace tava
