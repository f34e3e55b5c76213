#pragma once
/// What the Design dock says about a design's budget: each method's minimum (the one
/// check_design_settings enforces at Start, so the spin box can enforce it as the method changes)
/// and, when a design ends, why it used fewer simulations than its budget.
#include <QString>
#include <string>

namespace automode::studio {

/// The smallest budget `method` accepts with the studio's settings (Vanilla 12, Chocolate 900,
/// EvoStick 2 000); 1 for an unknown method.
long method_minimum_budget(const std::string& method);

/// "474 of 500 simulations used; the race ended early: …" from design.json's figures.
QString budget_use_text(long used, long budget, const std::string& stop_reason);

}  // namespace automode::studio
