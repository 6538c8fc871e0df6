/// @file
/// Explicit instantiation helpers (docs/architecture.md, "Templates compiled once"). A
/// header declares what src/instances/ compiles with RNSIM_INSTANCES(extern template, ...)
/// under RNSIM_EXTERN_TEMPLATES (defined for every target that links rnsim::instances), and
/// the source file instantiates the same list with RNSIM_INSTANCES(template, ...): one list
/// serves both. (The law adapters, one file per law, are listed in control/rate_law.hpp.)
#pragma once

/// Applies X(PREFIX, ...) to the list LIST: X names one entity, PREFIX is `template` (the
/// instantiation) or `extern template` (its declaration).
#define RNSIM_INSTANCES(PREFIX, LIST, X) LIST(PREFIX, X)

/// The scalars rnsim compiles its instantiations for: X(PREFIX, Scalar) for each.
#define RNSIM_SCALAR_INSTANCES(PREFIX, X) X(PREFIX, double) X(PREFIX, Dual<double>)

/// Declares, inside the class template T, the constructor from a model and the copy, move
/// and destructor that RNSIM_DEFAULTED_SPECIAL_MEMBERS defines below it.
#define RNSIM_DECLARE_SPECIAL_MEMBERS(T, MODEL) \
  explicit T(const MODEL& model);               \
  T(const T&);                                  \
  T(T&&) noexcept;                              \
  T& operator=(const T&);                       \
  T& operator=(T&&) noexcept;                   \
  ~T();

/// Out-of-line (not inline) defaulted copy, move and destructor of the class template
/// T<Scalar>, so that `extern template struct T<S>` keeps other translation units from
/// compiling them (implicitly defined members are inline and would be compiled in each).
#define RNSIM_DEFAULTED_SPECIAL_MEMBERS(T)                          \
  template <typename Scalar>                                        \
  T<Scalar>::T(const T&) = default;                                 \
  template <typename Scalar>                                        \
  T<Scalar>::T(T&&) noexcept = default;                             \
  template <typename Scalar>                                        \
  T<Scalar>& T<Scalar>::operator=(const T&) = default;              \
  template <typename Scalar>                                        \
  T<Scalar>& T<Scalar>::operator=(T&&) noexcept = default;          \
  template <typename Scalar>                                        \
  T<Scalar>::~T() = default;

/// One Data buffer class (planar or spatial, whichever namespace it is expanded in).
#define RNSIM_DATA_INSTANCE(PREFIX, S) PREFIX struct DataTpl<S>;
