// Test support umbrella: xform, GLM, the bridge, references, generators.
#ifndef XFORM_TEST_HPP
#define XFORM_TEST_HPP

#include <gtest/gtest.h>

#include <xform/xform.hpp>
#include <xform/glm.hpp>

#include "generators.hpp"
#include "reference.hpp"

/// Expects `err` (long double, absolute) to be at most `bound` epsilons of T, printing both.
#define XT_EXPECT_EPS(T, err, bound)                                                               \
    EXPECT_LE(static_cast<long double>(err) / ::xt::eps<T>(), static_cast<long double>(bound))     \
        << #err " in eps of " << (sizeof(T) == 4 ? "float" : "double")

#endif // XFORM_TEST_HPP
