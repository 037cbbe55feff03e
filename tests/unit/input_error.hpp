#pragma once
// Runs f, expects it to throw an InputError and returns its message (a failure otherwise).
#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "core/errors.hpp"

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const poroheart::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing thrown";
  return {};
}
