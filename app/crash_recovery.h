#pragma once
/// What a studio that crashed (or was killed) left behind, offered back on the next start: a C-Human
/// session that was running, resumed with its clock, and the design it was editing. One design is
/// recovered per start, so a recovered design is never replaced by another one without a question;
/// an autosave folder is removed only once its content is back or the user declined it.
#include <QString>
#include <functional>

namespace automode::studio {

class MainWindow;

/// a yes/no question (title, text); the window asks with a message box, tests answer directly
using RecoveryQuestion = std::function<bool(const QString& title, const QString& text)>;
/// a failure to report (title, message)
using RecoveryWarning = std::function<void(const QString& title, const QString& message)>;

/// Offers back what the studios that ended without closing left under `autosave_root`; returns how
/// many sessions and designs were recovered.
int offer_crash_recovery(MainWindow& window, const QString& autosave_root, const RecoveryQuestion& ask,
                         const RecoveryWarning& warn);

}  // namespace automode::studio
