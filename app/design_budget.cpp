#include "app/design_budget.h"

#include <QObject>

#include "core/design/chocolate.h"
#include "core/design/evostick.h"
#include "core/design/vanilla.h"

namespace automode::studio {

long method_minimum_budget(const std::string& method) {
  // the formulas check_design_settings applies to the default settings
  if (method == "vanilla") return vanilla_minimum_budget(VanillaSettings{});
  if (method == "chocolate") return chocolate_minimum_budget(ChocolateSettings{}, ParameterSpace::pfsm());
  if (method == "evostick") return evostick_minimum_budget(EvoStickSettings{});
  return 1;
}

QString budget_use_text(long used, long budget, const std::string& reason) {
  QString text = QObject::tr("%1 of %2 simulations used").arg(used).arg(budget);
  if (used >= budget) return text;
  // the stop rules of race.cpp and chocolate.cpp, in words
  QString why;
  if (reason == "survivors")
    why = QObject::tr("the race ended early: the candidates still alive were no more than the survivors it keeps");
  else if (reason == "budget")
    why = QObject::tr("the budget left could not pay for one more instance of every candidate still alive");
  else if (reason == "iteration budget")
    why = QObject::tr("the budget left was too small for another iteration's race");
  else if (reason == "no elimination")
    why = QObject::tr("the elitist race stopped after tests that eliminated no candidate");
  else if (reason == "generations")
    why = QObject::tr("the budget left was too small for another generation");
  else if (!reason.empty())
    why = QString::fromStdString(reason);
  return why.isEmpty() ? text : text + QStringLiteral("; ") + why;
}

}  // namespace automode::studio
