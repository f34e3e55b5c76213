#include "app/unsaved_changes.h"

#include <QMessageBox>

namespace automode::studio {

UnsavedChoice ask_unsaved_changes(QWidget* parent, const QString& action, const QString& what) {
  QMessageBox box(QMessageBox::Warning, action, what, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                  parent);
  box.setInformativeText(QObject::tr("Save the changes first?"));
  box.setDefaultButton(QMessageBox::Cancel);
  box.setEscapeButton(QMessageBox::Cancel);
  switch (box.exec()) {
    case QMessageBox::Save: return UnsavedChoice::Save;
    case QMessageBox::Discard: return UnsavedChoice::Discard;
    default: return UnsavedChoice::Cancel;
  }
}

}  // namespace automode::studio
