/// @file
/// Joint types, limits and the tree ordering shared by the planar and the spatial backends.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace rnsim {

/// Joint connecting a body to its parent.
enum class JointType { Revolute, Prismatic, Fixed };

/// Human-readable name of a joint type ("revolute", "prismatic", "fixed").
inline const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    default: return "fixed";
  }
}

/// Limits of a moving joint (URDF <limit>), in SI units: [rad], [rad/s], [N m] for
/// revolute joints, [m], [m/s], [N] for prismatic ones. Infinite means none.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();   ///< position lower bound
  double upper = std::numeric_limits<double>::infinity();    ///< position upper bound
  double velocity = std::numeric_limits<double>::infinity(); ///< max |rate|
  double effort = std::numeric_limits<double>::infinity();   ///< max |torque or force|
  /// True if any limit is finite.
  bool any() const {
    return std::isfinite(lower) || std::isfinite(upper) || std::isfinite(velocity) || std::isfinite(effort);
  }
};

namespace detail {

/// Depth-first preorder of body specs (each with .name and .parent; specs[0] the root,
/// children in the order they were added), iterative: a deep chain needs no stack.
template <typename Spec>
std::vector<int> preorder(const std::vector<Spec>& specs) {
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(specs.size()); ++i) index[specs[i].name] = i;
  std::vector<std::vector<int>> children(specs.size());
  for (int i = 1; i < static_cast<int>(specs.size()); ++i) children[index.at(specs[i].parent)].push_back(i);
  std::vector<int> order, stack{0};
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    order.push_back(s);
    for (auto it = children[s].rbegin(); it != children[s].rend(); ++it) stack.push_back(*it);
  }
  return order;
}

/// Sets each body's last_descendant (bodies in preorder, each with .parent): a subtree is
/// the contiguous range [i, last_descendant], its end the largest of its children's (O(n)).
template <typename Bodies>
void setSubtreeRanges(Bodies& bodies) {
  const int nb = static_cast<int>(bodies.size());
  for (int i = 0; i < nb; ++i) bodies[i].last_descendant = i;
  for (int i = nb - 1; i > 0; --i) {
    auto& p = bodies[bodies[i].parent];
    p.last_descendant = std::max(p.last_descendant, bodies[i].last_descendant);
  }
}

}  // namespace detail

}  // namespace rnsim
