/**
 * \file rigid_mrpt.hpp
 * MRPT's namespaces onto rigid's: a program written against `mrpt::poses`,
 * `mrpt::math`, `mrpt::random` and MRPT's small helpers builds against
 * rigid.hpp by including this header in place of its `<mrpt/…>` headers
 * (scripts/mrpt_unittests.sh builds MRPT 2.5.8's own unit tests this way).
 * Needs Eigen 3.3 or later, as MRPT does.
 */
#ifndef RIGID_MRPT_HPP
#define RIGID_MRPT_HPP

#include <Eigen/Dense>

#include "rigid.hpp"

/** MRPT's names, each a rigid one. */
namespace mrpt {
using namespace rigid;
/** `mrpt::math`: rigid::math. */
namespace math {
using namespace rigid::math;
}
/** `mrpt::poses`: rigid::poses. */
namespace poses {
using namespace rigid::poses;
}
}  // namespace mrpt

#endif
