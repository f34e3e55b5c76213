#include "views/fsm_palette.h"

#include <QLabel>
#include <QListWidget>
#include <QMimeData>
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

// a list whose items drag as kBehaviourMimeType (the behaviour list; the conditions do not drag)
class ModuleList : public QListWidget {
 public:
  ModuleList(QWidget* parent, const char* mime_type) : QListWidget(parent), mime_type_(mime_type) {
    // the items flow in rows: the six modules take a few short rows of a narrow column instead of
    // six lines, which leaves the inspector below its height at 1280x800
    setFlow(QListView::LeftToRight);
    setWrapping(true);
    setResizeMode(QListView::Adjust);
    setSpacing(1);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    if (!mime_type_) return;
    setDragEnabled(true);
    setDragDropMode(QAbstractItemView::DragOnly);
    setDefaultDropAction(Qt::CopyAction);
  }

  // as high as its rows at the width it has (no scroll bar), however many the names need
  QSize sizeHint() const override {
    const int rows = contentsSize().height();
    const int fallback = 3 * (fontMetrics().height() + 4);
    return QSize(QListWidget::sizeHint().width(), (rows > 0 ? rows : fallback) + 2 * frameWidth() + 2);
  }
  QSize minimumSizeHint() const override { return QSize(60, sizeHint().height()); }

 protected:
  void updateGeometries() override {
    QListWidget::updateGeometries();
    if (contentsSize().height() != laid_out_height_) {
      laid_out_height_ = contentsSize().height();
      updateGeometry();  // the rows changed with the width: ask the layout for the new height
    }
  }
  QStringList mimeTypes() const override { return mime_type_ ? QStringList{mime_type_} : QStringList{}; }
  QMimeData* mimeData(const QList<QListWidgetItem*>& items) const override {
    if (!mime_type_ || items.isEmpty()) return nullptr;
    auto* data = new QMimeData;
    data->setData(mime_type_, QByteArray::number(items.front()->data(Qt::UserRole).toInt()));
    return data;
  }

 private:
  const char* mime_type_;
  int laid_out_height_ = -1;
};

QListWidget* module_list(std::span<const ModuleSpec> modules, QWidget* parent, const char* mime_type) {
  auto* list = new ModuleList(parent, mime_type);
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
  behaviours_ = module_list(behaviours(), this, kBehaviourMimeType);
  conditions_ = module_list(conditions(), this, nullptr);
  behaviours_->setToolTip(tr("Drag a behaviour onto the canvas, or double-click it, to add a state; a click makes it "
                             "the behaviour a double-click on the canvas adds"));
  conditions_->setToolTip(tr("The condition of transitions drawn with Shift- or right-drag"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(new QLabel(tr("Behaviours"), this));
  layout->addWidget(behaviours_);
  layout->addWidget(new QLabel(tr("Conditions"), this));
  layout->addWidget(conditions_);
  layout->addStretch(1);
  select_id(behaviours_, behaviours().front().id);
  select_id(conditions_, default_condition());
  // a double-click, not a click: a click that adds a state is too easy to make by mistake
  connect(behaviours_, &QListWidget::itemDoubleClicked, this,
          [this](QListWidgetItem* item) { emit behaviourActivated(item->data(Qt::UserRole).toInt()); });
  connect(behaviours_, &QListWidget::currentRowChanged, this, [this] { emit currentBehaviourChanged(currentBehaviour()); });
  connect(conditions_, &QListWidget::currentRowChanged, this, [this] { emit currentConditionChanged(currentCondition()); });
}

int FsmPalette::currentBehaviour() const { return id_of(behaviours_); }
void FsmPalette::setCurrentBehaviour(int behaviour) { select_id(behaviours_, behaviour); }
int FsmPalette::currentCondition() const { return id_of(conditions_); }
void FsmPalette::setCurrentCondition(int condition) { select_id(conditions_, condition); }

}  // namespace automode::views
