// A scalar made of two numbers computed side by side (rga::shadow<T, H>: the program's working
// value in T and a reference value in H, <rga/shadow.hpp>): split_scalar<S> says how to take it
// apart and put it back together, so that a product of such values computes each part with the
// kernel of the part's own type (core/products.hpp). That is what keeps a shadow's working parts
// the float program's values bit for bit whatever kernel a float product runs: they are that
// kernel's results. core names no such scalar; their headers specialize this.
#pragma once

#include "config.hpp"

RGA_BEGIN_NAMESPACE

namespace detail {

// Not split (every scalar but those whose headers specialize it). A specialization has
// split = true, working_type and reference_type, and static constexpr working(s), reference(s)
// and join(w, r).
template <class S>
struct split_scalar {
  static constexpr bool split = false;
};

}  // namespace detail

RGA_END_NAMESPACE
