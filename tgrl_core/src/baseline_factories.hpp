// Factories of the baselines of baselines.md, each in its own file (private header; the registry
// in algorithms.cpp lists them).
#pragma once
#include <memory>

#include "tgrl_core/algorithm.hpp"

namespace tgrl {
std::unique_ptr<Algorithm> make_cosil(const AlgorithmContext& ctx, ConfigReader& r);    // cosil.cpp
std::unique_ptr<Algorithm> make_advisor(const AlgorithmContext& ctx, ConfigReader& r);  // advisor.cpp
std::unique_ptr<Algorithm> make_pbrs(const AlgorithmContext& ctx, ConfigReader& r);     // pbrs.cpp
}  // namespace tgrl
