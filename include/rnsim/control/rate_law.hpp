/// @file
/// RateLaw: one phase law of control/laws.hpp behind a virtual interface, evaluated in
/// double (the command) and in Dual<double> (its exact time derivative). The simulator,
/// the sweeps and Python hold laws as std::shared_ptr<const RateLaw> (planar) or
/// std::shared_ptr<const spatial::RateLaw>.
#pragma once

#include <memory>
#include <string>
#include <type_traits>

#include "rnsim/control/laws.hpp"
#include "rnsim/math/dual.hpp"

namespace rnsim {

using DualD = Dual<double>;
using VectorXdual = Eigen::Matrix<DualD, Eigen::Dynamic, 1>;

/// A joint-rate law of task dimension D (2 planar, 3 spatial position, 6 spatial pose), type-erased. Pure: every
/// method is const; what a phase needs to remember lives in the PhaseState that begin()
/// returns.
template <int D>
class RateLawTpl {
 public:
  using Terms = TaskTermsTpl<double, D>;
  using DualTerms = TaskTermsTpl<DualD, D>;
  using Workspace = TaskWorkspaceTpl<double, D>;
  using DualWorkspace = TaskWorkspaceTpl<DualD, D>;
  using Target = EndEffectorTargetTpl<D>;
  using TaskJacobian = Eigen::Matrix<double, D, Eigen::Dynamic>;

  virtual ~RateLawTpl() = default;
  /// Controller name as in plans and the registry ("split_ptp", ...).
  virtual const std::string& kind() const = 0;
  /// Frame the law's task terms must be computed in.
  virtual TaskFrame taskFrame() const = 0;
  /// Phase start: what the law records, from the terms at the start state.
  virtual PhaseState begin(const Terms& terms) const = 0;
  /// dtheta_ref (dim n) in double at phase time @p t [s].
  virtual void rates(const Terms& terms, const PhaseState& state, double t, Workspace& ws,
                     Eigen::VectorXd& dtheta) const = 0;
  /// dtheta_ref in Dual<double> (value and directional derivative along the motion).
  virtual void rates(const DualTerms& terms, const PhaseState& state, const DualD& t, DualWorkspace& ws,
                     VectorXdual& dtheta) const = 0;
  /// The law's task Jacobian at @p terms (J^ for split_ptp, J_FAR otherwise), computed
  /// into @p ws; returns a reference to it.
  virtual const TaskJacobian& taskJacobian(const Terms& terms, Workspace& ws) const = 0;
  /// End-effector target, or nullptr for joint-space laws.
  virtual const Target* target() const = 0;
};

/// The planar laws' interface.
using RateLaw = RateLawTpl<2>;
namespace spatial {
/// The spatial laws' interface (position tasks).
using RateLaw = RateLawTpl<3>;
/// The spatial pose laws' interface (position and orientation tasks, J_FAR 6 x n).
using PoseRateLaw = RateLawTpl<6>;
}  // namespace spatial

namespace detail {
template <typename Law, typename = void>
struct HasTarget : std::false_type {};
template <typename Law>
struct HasTarget<Law, std::void_t<decltype(std::declval<const Law&>().target)>> : std::true_type {};
}  // namespace detail

/// Wraps one law struct of control/laws.hpp; its name is Law::kKind. The member functions
/// are defined below the class (not inline), so that a translation unit that sees the
/// library's `extern template` declarations (rnsim/instances.hpp) does not compile them
/// again.
template <typename Law>
class LawAdapter final : public RateLawTpl<Law::kTaskDim> {
  using Base = RateLawTpl<Law::kTaskDim>;

 public:
  explicit LawAdapter(Law law) : law(std::move(law)), kind_(Law::kKind) {}
  const std::string& kind() const override { return kind_; }
  TaskFrame taskFrame() const override { return law.taskFrame(); }
  PhaseState begin(const typename Base::Terms& terms) const override;
  void rates(const typename Base::Terms& terms, const PhaseState& state, double t, typename Base::Workspace& ws,
             Eigen::VectorXd& dtheta) const override;
  void rates(const typename Base::DualTerms& terms, const PhaseState& state, const DualD& t,
             typename Base::DualWorkspace& ws, VectorXdual& dtheta) const override;
  const typename Base::TaskJacobian& taskJacobian(const typename Base::Terms& terms,
                                                  typename Base::Workspace& ws) const override;
  const typename Base::Target* target() const override {
    if constexpr (detail::HasTarget<Law>::value)
      return &law.target;
    else
      return nullptr;
  }
  const Law law;  ///< the wrapped parameters

 private:
  std::string kind_;
};

template <typename Law>
PhaseState LawAdapter<Law>::begin(const typename Base::Terms& terms) const {
  return law.begin(terms);
}

template <typename Law>
void LawAdapter<Law>::rates(const typename Base::Terms& terms, const PhaseState& state, double t,
                            typename Base::Workspace& ws, Eigen::VectorXd& dtheta) const {
  law.rates(terms, state, t, ws, dtheta);
}

template <typename Law>
void LawAdapter<Law>::rates(const typename Base::DualTerms& terms, const PhaseState& state, const DualD& t,
                            typename Base::DualWorkspace& ws, VectorXdual& dtheta) const {
  law.rates(terms, state, t, ws, dtheta);
}

template <typename Law>
const typename LawAdapter<Law>::Base::TaskJacobian& LawAdapter<Law>::taskJacobian(const typename Base::Terms& terms,
                                                                                 typename Base::Workspace& ws) const {
  return law.taskJacobian(terms, ws);
}

/// A shared RateLaw from a law struct, named by the law's kind (Law::kKind).
template <typename Law>
std::shared_ptr<const RateLawTpl<Law::kTaskDim>> makeLaw(Law law) {
  return std::make_shared<const LawAdapter<Law>>(std::move(law));
}

/// Every law adapter the library uses: the 7 laws of control/laws.hpp for planar (D = 2)
/// and spatial position tasks (D = 3), and the 3 pose laws (D = 6); X(Law) per adapter.
#define RNSIM_LAW_ADAPTERS_OF_DIM(X, D)                                                                     \
  X(HoldLawTpl<D>) X(JointQuinticLawTpl<D>) X(RwAttitudeLawTpl<D>) X(FarTransposeLawTpl<D>) X(RnsPinvLawTpl<D>) \
  X(SplitPtpLawTpl<D>) X(RnsJointPtpLawTpl<D>)
#define RNSIM_POSE_LAW_ADAPTERS(X) X(FarTransposeLawTpl<6>) X(RnsPinvLawTpl<6>) X(SplitPtpLawTpl<6>)
#define RNSIM_FOR_EACH_LAW_ADAPTER(X) \
  RNSIM_LAW_ADAPTERS_OF_DIM(X, 2) RNSIM_LAW_ADAPTERS_OF_DIM(X, 3) RNSIM_POSE_LAW_ADAPTERS(X)

/// One law adapter (and its makeLaw) as src/instances/law_NAME.cpp compiles it.
#define RNSIM_LAW_ADAPTER_INSTANCE(PREFIX, L) \
  PREFIX class LawAdapter<L>;                  \
  PREFIX std::shared_ptr<const RateLawTpl<L::kTaskDim>> makeLaw<L>(L);
#ifdef RNSIM_EXTERN_TEMPLATES
// Compiled once, in src/instances/law_NAME.cpp (rnsim::instances; docs/architecture.md).
#define RNSIM_EXTERN_LAW_ADAPTER(L) RNSIM_LAW_ADAPTER_INSTANCE(extern template, L)
RNSIM_FOR_EACH_LAW_ADAPTER(RNSIM_EXTERN_LAW_ADAPTER)
#undef RNSIM_EXTERN_LAW_ADAPTER
#endif

}  // namespace rnsim
