// Test helper shared by the suites that check what a loader says about a bad file.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "rcvsim/core/result.h"

namespace rcvsim::test {

/// The first error on `field`; where there is none the test fails, naming the errors there were,
/// and gets an empty error.
template <typename T>
const Error& errorOn(const Result<T>& result, const std::string& field) {
  for (const Error& e : result.errors())
    if (e.field == field) return e;
  ADD_FAILURE() << "no error on `" << field << "`; got:\n" << result.describeErrors();
  static const Error none{};
  return none;
}

}  // namespace rcvsim::test
