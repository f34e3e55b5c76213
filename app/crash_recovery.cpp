#include "app/crash_recovery.h"

#include <QFileInfo>
#include <QObject>

#include "app/autosave.h"
#include "app/main_window.h"

namespace automode::studio {

int offer_crash_recovery(MainWindow& window, const QString& autosave_root, const RecoveryQuestion& ask,
                         const RecoveryWarning& warn) {
  int recovered = 0;
  bool design_recovered = false;
  for (const Autosaver::Orphan& orphan : Autosaver::orphans(autosave_root)) {
    bool keep = false;  // something is still to be offered or could not be restored
    if (!orphan.session_record.isEmpty() && QFileInfo::exists(orphan.session_record)) {
      const QString title = QObject::tr("Resume the C-Human session");
      if (ask(title, QObject::tr("The studio did not close cleanly while a C-Human session was running (%1). Resume "
                                 "it with its clock?").arg(orphan.session_record))) {
        QString error;
        if (window.resumeSessionRecord(orphan.session_record, &error)) {
          ++recovered;
        } else {
          warn(title, error);
          keep = true;
        }
      }
    }
    if (!orphan.fsm_json.isEmpty()) {
      if (design_recovered) {
        keep = true;  // the editor holds a recovered design already: the next start offers this one
      } else {
        const QString title = QObject::tr("Recover the design");
        const QString from = orphan.original_file.isEmpty() ? QObject::tr("an unsaved design") : orphan.original_file;
        if (ask(title, QObject::tr("The studio did not close cleanly. The design it was editing (%1) was autosaved at "
                                   "%2. Recover it?").arg(from, orphan.saved.toLocalTime().toString(Qt::TextDate)))) {
          QString error;
          if (window.recoverDesign(orphan, &error)) {
            ++recovered;
            design_recovered = true;
          } else {
            warn(title, error);
            keep = true;
          }
        }
      }
    }
    if (!keep) Autosaver::discard(orphan);
  }
  return recovered;
}

}  // namespace automode::studio
