#pragma once
/// The Qt application the CLI's report painters need (fonts), on the offscreen platform unless
/// the user chose one, with Qt's note about a missing XDG_RUNTIME_DIR silenced.
#include <memory>

class QGuiApplication;

namespace automode::cli {

/// Keep the result alive while painting; one per process.
std::unique_ptr<QGuiApplication> start_offscreen_qt();

}  // namespace automode::cli
