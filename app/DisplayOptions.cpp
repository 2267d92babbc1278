#include "DisplayOptions.h"

#include "common/Text.h"
#include "device/TrackerFactory.h"
#include "formats/DisplayConfigFile.h"

namespace osteon::app {
namespace {

// "WIDTHxHEIGHT" with both within [low, high]; errors name the option.
Expected<std::pair<double, double>> parseExtent(const std::string& text, const std::string& option, double low,
                                                double high, const std::string& unit) {
  const auto parts = split(toLower(text), 'x');
  const auto w = parts.size() == 2 ? parseNumbers(parts[0], ',') : std::nullopt;
  const auto h = parts.size() == 2 ? parseNumbers(parts[1], ',') : std::nullopt;
  if (!w || !h || w->size() != 1 || h->size() != 1 || w->front() < low || h->front() < low || w->front() > high ||
      h->front() > high)
    return badInput(option + ": '" + text + "' is not WIDTHxHEIGHT in " + unit + " (" + formatNumber(low) + " to " +
                    formatNumber(high) + " each)");
  return std::pair<double, double>(w->front(), h->front());
}

}  // namespace

Status applyDisplayOptions(const DisplayCliOptions& cli, viewer::ViewerOptions& options) {
  auto size = parseExtent(cli.size.value_or("1280x800"), "--size", 64, 8192, "pixels");
  if (!size) return size.error();
  const int width = static_cast<int>(size->first), height = static_cast<int>(size->second);
  if (!cli.display.empty()) {
    if (cli.screen_mm || cli.distance_mm)
      return badInput("--screen and --distance describe one monitor; " + cli.display + " already gives the screens");
    auto config = formats::readDisplayConfig(cli.display);
    if (!config) return config.error();
    options.display = std::move(*config);
    options.life_size = true;
    if (cli.size)  // every window this size, not fullscreen: a CAVE's config tried on a desktop
      for (device::WindowConfig& w : options.display.windows) {
        w.width = width;
        w.height = height;
        w.fullscreen = false;
      }
  } else {
    auto screen = parseExtent(cli.screen_mm.value_or("520x325"), "--screen", 50, 20000, "mm");
    if (!screen) return screen.error();
    const double distance = cli.distance_mm.value_or(600);
    if (distance < 100 || distance > 20000) return badInput("--distance: must be within 100 … 20000 mm");
    options.display = device::singleScreenDisplay(screen->first, screen->second, distance, 64, width, height);
  }
  if (cli.ipd_mm) {
    if (*cli.ipd_mm < 40 || *cli.ipd_mm > 90) return badInput("--ipd: must be within 40 … 90 mm");
    options.display.interpupillary_mm = *cli.ipd_mm;
  }
  if (cli.stereo) {
    auto stereo = device::parseStereoMode(*cli.stereo);
    if (!stereo) return badInput("--stereo: unknown mode '" + *cli.stereo + "' (" + device::stereoModeNames() + ")");
    options.display.stereo = *stereo;
  }
  if (cli.overlay_screen) {
    options.display.overlay_screen = *cli.overlay_screen;
    if (Status s = device::validateDisplay(options.display); !s)
      return badInput("--overlay-screen: " + s.error().message);
  }
  if (cli.tracker) {
    auto tracker = device::parseTrackerSpec(*cli.tracker, options.display.tracker);
    if (!tracker) return tracker.error();
    options.display.tracker = *tracker;
  }
  return {};
}

void addDisplayOptions(CLI::App& command, DisplayCliOptions& options) {
  command.add_option(
      "--size", options.size,
      "window size in pixels, WIDTHxHEIGHT (default 1280x800; with --display: every window, not fullscreen)");
  command.add_option("--display", options.display,
                     "display config (YAML): screens, windows, stereo, eyes, tracker; see config/displays/");
  command.add_option("--stereo", options.stereo,
                     std::string("stereo mode (default mono): ") + device::stereoModeNames());
  command.add_option("--screen", options.screen_mm,
                     "one monitor: the image's size on the screen, WIDTHxHEIGHT mm (default 520x325)");
  command.add_option("--distance", options.distance_mm,
                     "one monitor: the untracked head's distance from the screen, mm (default 600)");
  command.add_option("--ipd", options.ipd_mm, "interpupillary distance, mm (default 64)");
  command.add_option("--overlay-screen", options.overlay_screen,
                     "the screen (by its name in the display config) that shows the text overlay (default: the first)");
  command.add_option("--tracker", options.tracker, "tracker (default none):" + device::trackerHelp());
}

}  // namespace osteon::app
