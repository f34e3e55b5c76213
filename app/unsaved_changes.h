#pragma once
/// The question asked before work would be lost (quit, open, new, another task): save, discard or
/// cancel. The window asks through a replaceable function so tests can answer it.
#include <QString>
#include <functional>

class QWidget;

namespace automode::studio {

enum class UnsavedChoice { Save, Discard, Cancel };

/// what is about to happen ("Quit", "Open another file", …) and what would be lost
using UnsavedPrompt = std::function<UnsavedChoice(const QString& action, const QString& what)>;

/// a modal message box with Save / Discard / Cancel (Cancel is the default and Escape)
UnsavedChoice ask_unsaved_changes(QWidget* parent, const QString& action, const QString& what);

}  // namespace automode::studio
