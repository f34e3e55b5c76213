#include "views/fsm_palette.h"

#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

#include "core/fsm/fsm_validator.h"
#include "core/modules/module_registry.h"
#include "views/fsm_defaults.h"
#include "views/fsm_labels.h"

namespace automode::views {

namespace {

// the module's description and the domain of each parameter, for the tooltip
QString module_tooltip(const ModuleSpec& m) {
  QString tip = QString("<b>%1</b> (%2, id %3)<br>%4").arg(qstr(m.label), qstr(m.name)).arg(m.id).arg(qstr(m.description));
  for (const ParameterSpec& p : m.params)
    tip += QString("<br>%1 (%2): %3, %4")
               .arg(qstr(p.symbol), qstr(p.flag), QString::fromStdString(describe_domain(p)), qstr(p.meaning));
  return tip;
}

QListWidget* module_list(std::span<const ModuleSpec> modules, QWidget* parent) {
  auto* list = new QListWidget(parent);
  for (const ModuleSpec& m : modules) {
    auto* item = new QListWidgetItem(qstr(m.label), list);
    item->setData(Qt::UserRole, m.id);
    item->setToolTip(module_tooltip(m));
  }
  return list;
}

int id_of(const QListWidget* list) {
  const QListWidgetItem* item = list->currentItem();
  return item ? item->data(Qt::UserRole).toInt() : -1;
}

void select_id(QListWidget* list, int id) {
  for (int row = 0; row < list->count(); ++row)
    if (list->item(row)->data(Qt::UserRole).toInt() == id) list->setCurrentRow(row);
}

}  // namespace

FsmPalette::FsmPalette(QWidget* parent) : QWidget(parent) {
  behaviours_ = module_list(behaviours(), this);
  conditions_ = module_list(conditions(), this);
  behaviours_->setToolTip(tr("Click a behaviour to add a state; double-click on the canvas adds the current one"));
  conditions_->setToolTip(tr("The condition of transitions drawn with Shift- or right-drag"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(new QLabel(tr("Behaviours"), this));
  layout->addWidget(behaviours_, 3);
  layout->addWidget(new QLabel(tr("Conditions"), this));
  layout->addWidget(conditions_, 3);
  select_id(behaviours_, behaviours().front().id);
  select_id(conditions_, default_condition());
  connect(behaviours_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { emit behaviourActivated(item->data(Qt::UserRole).toInt()); });
  connect(behaviours_, &QListWidget::currentRowChanged, this, [this] { emit currentBehaviourChanged(currentBehaviour()); });
  connect(conditions_, &QListWidget::currentRowChanged, this, [this] { emit currentConditionChanged(currentCondition()); });
}

int FsmPalette::currentBehaviour() const { return id_of(behaviours_); }
void FsmPalette::setCurrentBehaviour(int behaviour) { select_id(behaviours_, behaviour); }
int FsmPalette::currentCondition() const { return id_of(conditions_); }
void FsmPalette::setCurrentCondition(int condition) { select_id(conditions_, condition); }

}  // namespace automode::views
