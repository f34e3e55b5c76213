#pragma once
/// `automode-studio --screenshots DIR`: plays the studio as a new user would (a run of the Fig. 2
/// design, a 10-seed test, a short Chocolate design, a C-Human session) and saves a PNG of each
/// main view into DIR, then quits. `./studio screenshots` runs it under Xvfb for docs/screenshots/.
#include <QString>

namespace automode::studio {

class MainWindow;

void start_screenshot_tour(MainWindow& window, const QString& dir);

}  // namespace automode::studio
