#include "views/fsm_inspector.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

#include "core/fsm/fsm_validator.h"
#include "core/modules/module_registry.h"
#include "views/checked_spin_box.h"
#include "views/fsm_document.h"
#include "views/fsm_labels.h"

namespace automode::views {

namespace {

// a combo box that shrinks with a narrow inspector instead of widening it to its longest item
QComboBox* narrow_combo(QWidget* parent) {
  auto* combo = new QComboBox(parent);
  combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  combo->setMinimumContentsLength(8);
  return combo;
}

QComboBox* module_combo(std::span<const ModuleSpec> modules, QWidget* parent) {
  auto* combo = narrow_combo(parent);
  for (const ModuleSpec& m : modules) combo->addItem(qstr(m.label), m.id);
  return combo;
}

void select_data(QComboBox* combo, int value) {
  const QSignalBlocker block(combo);
  combo->setCurrentIndex(combo->findData(value));
}

int to_slider(const ParameterSpec& spec, double value) {
  return spec.type == ParamType::Integer ? static_cast<int>(std::lround(value))
                                         : static_cast<int>(std::lround(value * FsmInspector::kRealScale));
}

}  // namespace

FsmInspector::FsmInspector(FsmDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  layout_ = new QVBoxLayout(this);
  layout_->setContentsMargins(4, 4, 4, 4);
  layout_->addStretch(1);
  connect(document_, &FsmDocument::changed, this, &FsmInspector::documentChanged);
  rebuild();
}

void FsmInspector::showState(int state) {
  state_ = state;
  edge_ = -1;
  document_->endParameterMerge();
  documentChanged();
}

void FsmInspector::showEdge(int state, int edge) {
  state_ = state;
  edge_ = edge;
  document_->endParameterMerge();
  documentChanged();
}

void FsmInspector::clear() {
  state_ = edge_ = -1;
  documentChanged();
}

QSlider* FsmInspector::parameterSlider(const QString& flag) const {
  for (const ParamRow& row : rows_)
    if (row.flag == flag) return row.slider;
  return nullptr;
}

QAbstractSpinBox* FsmInspector::parameterSpinBox(const QString& flag) const {
  for (const ParamRow& row : rows_)
    if (row.flag == flag) return row.int_box ? static_cast<QAbstractSpinBox*>(row.int_box) : row.real_box;
  return nullptr;
}

// what decides the set of controls; values alone are updated in place, so that a slider under
// the mouse survives the document's change it caused
QString FsmInspector::structureKey() const {
  const Pfsm& fsm = document_->fsm();
  if (state_ < 0) return "none";
  const PfsmState& s = fsm.states[state_];
  if (edge_ < 0) return QString("state %1 %2 %3").arg(state_).arg(s.behaviour).arg(fsm.states.size());
  return QString("edge %1 %2 %3 %4").arg(state_).arg(edge_).arg(s.edges[edge_].condition).arg(fsm.states.size());
}

void FsmInspector::documentChanged() {
  const Pfsm& fsm = document_->fsm();
  const bool state_ok = state_ >= 0 && state_ < static_cast<int>(fsm.states.size());
  if (!state_ok || (edge_ >= 0 && edge_ >= static_cast<int>(fsm.states[state_].edges.size()))) state_ = edge_ = -1;
  if (structureKey() != built_key_) rebuild();
  updateValues();
}

void FsmInspector::rebuild() {
  if (form_) {
    // deleteLater: the change may come from a signal of one of the form's own widgets
    form_->hide();
    form_->deleteLater();
  }
  behaviour_ = condition_ = target_ = nullptr;
  make_initial_ = nullptr;
  rows_.clear();
  built_key_ = structureKey();
  form_ = new QWidget(this);
  auto* form = new QFormLayout(form_);
  form->setContentsMargins(0, 0, 0, 0);
  // labels above their fields: the inspector is a narrow column beside the graph
  form->setRowWrapPolicy(QFormLayout::WrapAllRows);
  title_ = new QLabel(form_);
  title_->setWordWrap(true);
  form->addRow(title_);
  description_ = new QLabel(form_);
  description_->setWordWrap(true);
  layout_->insertWidget(0, form_);

  if (state_ < 0) {
    title_->setText(tr("Select a state or a transition to edit it."));
    return;
  }
  const Pfsm& fsm = document_->fsm();
  const PfsmState& s = fsm.states[state_];
  if (edge_ < 0) {
    behaviour_ = module_combo(behaviours(), form_);
    form->addRow(tr("Behaviour"), behaviour_);
    connect(behaviour_, &QComboBox::currentIndexChanged, this, [this] {
      if (state_ >= 0 && edge_ < 0) document_->setBehaviour(state_, behaviour_->currentData().toInt());
    });
    make_initial_ = new QPushButton(tr("Make initial state"), form_);
    make_initial_->setEnabled(state_ != 0);
    connect(make_initial_, &QPushButton::clicked, this, [this] {
      if (state_ > 0 && document_->makeInitial(state_)) emit selectionRequested(0, -1);
    });
    form->addRow(make_initial_);
    form->addRow(description_);
    addParameterRows(s.behaviour, true, form_, form);
    return;
  }
  condition_ = module_combo(conditions(), form_);
  form->addRow(tr("Condition"), condition_);
  connect(condition_, &QComboBox::currentIndexChanged, this, [this] {
    if (edge_ >= 0) document_->setCondition(state_, edge_, condition_->currentData().toInt());
  });
  target_ = narrow_combo(form_);
  for (int i = 0; i < static_cast<int>(fsm.states.size()); ++i)
    if (i != state_) target_->addItem(state_label(fsm, i), i);  // a self-loop is not offered
  form->addRow(tr("Target"), target_);
  connect(target_, &QComboBox::currentIndexChanged, this, [this] {
    if (edge_ >= 0) document_->setEdgeTarget(state_, edge_, target_->currentData().toInt());
  });
  form->addRow(description_);
  addParameterRows(s.edges[edge_].condition, false, form_, form);
}

void FsmInspector::addParameterRows(int module_id, bool behaviour, QWidget* form, QFormLayout* layout) {
  const ModuleSpec* module = behaviour ? find_behaviour(module_id) : find_condition(module_id);
  if (!module) return;
  for (const ParameterSpec& spec : module->params) {
    ParamRow row;
    row.flag = qstr(spec.flag);
    row.spec = &spec;
    auto* line = new QWidget(form);
    auto* h = new QHBoxLayout(line);
    h->setContentsMargins(0, 0, 0, 0);
    row.slider = new QSlider(Qt::Horizontal, line);
    row.slider->setRange(to_slider(spec, spec.min), to_slider(spec, spec.max));
    h->addWidget(row.slider, 1);
    const QString flag = row.flag;
    const bool integer = spec.type == ParamType::Integer;
    // names the parameter in a refusal, e.g. "S0 τ (rwm): "
    const QString symbol = QString("%1 (%2)").arg(qstr(spec.symbol), qstr(spec.flag));
    auto where = [this, symbol] {
      const QString owner = edge_ < 0 ? QString("S%1").arg(state_) : QString("S%1 transition %2").arg(state_).arg(edge_);
      return QString("%1 %2: ").arg(owner, symbol);
    };
    if (integer) {
      auto* box = new CheckedSpinBox(line);
      row.int_box = box;
      row.int_box->setRange(static_cast<int>(spec.min), static_cast<int>(spec.max));
      h->addWidget(row.int_box);
      connect(box, &CheckedSpinBox::refused, this, [this, where](const QString& why) { emit refused(where() + why); });
      connect(row.int_box, &QSpinBox::valueChanged, this, [this, flag](int v) { applyParameter(flag, v); });
      connect(row.int_box, &QSpinBox::editingFinished, document_, &FsmDocument::endParameterMerge);
    } else {
      auto* box = new CheckedDoubleSpinBox(line);
      row.real_box = box;
      connect(box, &CheckedDoubleSpinBox::refused, this, [this, where](const QString& why) { emit refused(where() + why); });
      row.real_box->setDecimals(2);
      row.real_box->setSingleStep(0.01);
      row.real_box->setRange(spec.min, spec.max);
      h->addWidget(row.real_box);
      connect(row.real_box, &QDoubleSpinBox::valueChanged, this,
              [this, flag](double v) { applyParameter(flag, std::round(v * kRealScale) / kRealScale); });
      connect(row.real_box, &QDoubleSpinBox::editingFinished, document_, &FsmDocument::endParameterMerge);
    }
    connect(row.slider, &QSlider::valueChanged, this, [this, flag, integer](int v) {
      applyParameter(flag, integer ? v : static_cast<double>(v) / kRealScale);
    });
    // the end of a drag ends the undo step
    connect(row.slider, &QSlider::sliderReleased, document_, &FsmDocument::endParameterMerge);
    const QString tip = QString("%1 (%2): %3, %4")
                            .arg(qstr(spec.symbol), qstr(spec.flag), QString::fromStdString(describe_domain(spec)),
                                 qstr(spec.meaning));
    line->setToolTip(tip);
    layout->addRow(QString("%1 (%2)").arg(qstr(spec.symbol), qstr(spec.flag)), line);
    rows_.push_back(row);
  }
}

void FsmInspector::applyParameter(const QString& flag, double value) {
  if (state_ < 0) return;
  if (edge_ < 0)
    document_->setStateParameter(state_, flag, value);
  else
    document_->setEdgeParameter(state_, edge_, flag, value);
  updateValues();  // a refused value springs back
}

void FsmInspector::updateValues() {
  if (state_ < 0) return;
  const Pfsm& fsm = document_->fsm();
  const PfsmState& s = fsm.states[state_];
  const ModuleParams* params = &s.params;
  const ModuleSpec* module = nullptr;
  if (edge_ < 0) {
    module = find_behaviour(s.behaviour);
    title_->setText(state_ == 0 ? tr("<b>S0</b> (initial state)") : tr("<b>S%1</b>").arg(state_));
    select_data(behaviour_, s.behaviour);
    if (make_initial_) make_initial_->setEnabled(state_ != 0);
  } else {
    const PfsmEdge& e = s.edges[edge_];
    module = find_condition(e.condition);
    params = &e.params;
    title_->setText(tr("<b>Transition %1 of S%2</b> → S%3").arg(edge_).arg(state_).arg(e.target));
    select_data(condition_, e.condition);
    const QSignalBlocker block(target_);
    for (int k = 0; k < target_->count(); ++k) target_->setItemText(k, state_label(fsm, target_->itemData(k).toInt()));
    target_->setCurrentIndex(target_->findData(e.target));
  }
  if (module) description_->setText(qstr(module->description));
  for (const ParamRow& row : rows_) {
    const double value = params->get(row.flag.toStdString()).value_or(row.spec->min);
    {
      const QSignalBlocker block(row.slider);
      row.slider->setValue(to_slider(*row.spec, value));
    }
    if (row.int_box) {
      const QSignalBlocker block(row.int_box);
      row.int_box->setValue(static_cast<int>(std::lround(value)));
    } else {
      const QSignalBlocker block(row.real_box);
      row.real_box->setValue(value);
    }
  }
}

}  // namespace automode::views
