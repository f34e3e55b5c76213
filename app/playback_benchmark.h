#pragma once
/// `automode-studio --bench-playback`: the studio's own speed figures (docs/performance.md):
/// runs played at "max" with visualisation off against the same runs headless, the frames the
/// arena view shows per second at 1×, and the cost of one arena paint.
namespace automode::studio {

class MainWindow;

/// Prints the figures on stdout; returns the process exit code (1 if a GUI score differs from headless).
int run_playback_benchmark(MainWindow& window, int runs = 20);

}  // namespace automode::studio
