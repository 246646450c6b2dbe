// report.html in a real browser: headless Chromium loads it and a script checks that every
// image decoded (naturalWidth > 0).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "report_fixture.h"
#include "spinpdr/report/report.h"
#include "test_support.h"

namespace spinpdr::report {
namespace {

const char* const kChromium = "/usr/bin/chromium";

// After the load event, writes "images=N broken=M <alts>" into the page, which --dump-dom
// prints.
const char* const kCheck = R"(<script>
window.addEventListener("load", function () {
  var imgs = document.images, broken = [];
  for (var i = 0; i < imgs.length; ++i)
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) broken.push(imgs[i].alt);
  var p = document.createElement("pre");
  p.id = "image-check";
  p.textContent = "images=" + imgs.length + " broken=" + broken.length + " " + broken.join("|");
  document.body.appendChild(p);
});
</script>
)";

// Loads `html` (with the check added) in headless Chromium; returns the check's line.
std::string browser_check(const test::TempDir& dir, std::string html) {
  const auto end = html.rfind("</body>");
  html.insert(end, kCheck);
  test::write_bytes(dir.file("check.html"), html);
  // --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start.
  const std::string cmd =
      std::string("timeout 120 ") + kChromium +
      " --headless --disable-gpu --no-sandbox --user-data-dir=" + dir.file("profile") +
      " --dump-dom file://" + dir.file("check.html") + " 2>/dev/null";
  int status = 0;
  const std::string dom = test::run_command(cmd, status);
  std::smatch m;
  const std::regex re("<pre id=\"image-check\">([^<]*)</pre>");
  return std::regex_search(dom, m, re) ? m[1].str()
                                       : "no result (status " + std::to_string(status) + ")";
}

TEST(ReportInBrowser, EveryImageLoads) {
  if (!std::filesystem::exists(kChromium))
    GTEST_SKIP() << kChromium << " is missing: install Debian's chromium package (marked test "
                 << "in share/apt-packages.txt) to check report.html in a real browser";
  test::TempDir dir;
  const std::string out = test::ReportBatch::get().copy_to(dir);
  render::RenderOptions o;
  o.width_px = 640;
  o.height_px = 480;
  write_report(out, o);
  const std::string html = test::read_bytes(out + "/report.html");
  EXPECT_EQ(browser_check(dir, html), "images=10 broken=0 ");
  // The check can fail: a damaged image is reported by its alt text.
  std::string damaged = html;
  const auto p = damaged.find("base64,iVBOR");
  ASSERT_NE(p, std::string::npos);
  damaged.replace(p + 7, 5, "AAAAA");
  const std::string r = browser_check(dir, damaged);
  EXPECT_EQ(r.rfind("images=10 broken=1 loop_a: Tracks of every algorithm", 0), 0u) << r;
}

}  // namespace
}  // namespace spinpdr::report
