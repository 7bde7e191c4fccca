#pragma once
// Where a term writes matrix entries (i, j, value): one walk of a term's derivatives fills a
// sparsity pattern, the values Ipopt asks for, or a test's dense matrix. A non-owning reference to
// a callable, so term interfaces stay virtual without templates and nothing is allocated.
#include <type_traits>

namespace momentum {

class EntrySink {
 public:
  template <class F>
  requires(!std::is_same_v<std::remove_cvref_t<F>, EntrySink>)
      EntrySink(F&& f)  // NOLINT(google-explicit-constructor): lambdas convert where a sink is taken
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o, int i, int j, double v) { (*static_cast<std::remove_reference_t<F>*>(o))(i, j, v); }) {}

  void operator()(int i, int j, double v) const { call_(object_, i, j, v); }

 private:
  void* object_;
  void (*call_)(void*, int, int, double);
};

}  // namespace momentum
