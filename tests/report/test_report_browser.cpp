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
      " --headless --disable-gpu --no-sandbox --window-size=1500,1000 --user-data-dir=" +
      dir.file("profile") + " --dump-dom file://" + dir.file("check.html") + " 2>/dev/null";
  int status = 0;
  const std::string dom = test::run_command(cmd, status);
  std::smatch m;
  const std::regex re("<pre id=\"image-check\">([^<]*)</pre>");
  return std::regex_search(dom, m, re) ? m[1].str()
                                       : "no result (status " + std::to_string(status) + ")";
}

// `html` in an iframe `width_px` wide (headless Chromium's window is at least 500 px wide; a
// srcdoc frame is a viewport of any width, and the same origin as the page that measures it):
// the check's line, "page=W overflow=N" with N how far the page is wider than its viewport.
std::string width_check(const test::TempDir& dir, const std::string& html, int width_px) {
  std::string escaped;
  for (char c : html) escaped += c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  const std::string w = std::to_string(width_px);
  return browser_check(dir,
                       "<!DOCTYPE html><html><body style=\"margin:0\"><iframe id=\"f\" "
                       "style=\"border:0\" width=\"" +
                           w + "\" height=\"900\" srcdoc=\"" + escaped +
                           "\"></iframe><script>window.addEventListener(\"load\", "
                           "function () { var d = document.getElementById(\"f\")"
                           ".contentDocument.documentElement; var p = document.createElement"
                           "(\"pre\"); p.id = \"image-check\"; p.textContent = \"page=\" + "
                           "d.scrollWidth + \" overflow=\" + Math.max(0, d.scrollWidth - "
                           "d.clientWidth) + \" viewport=\" + d.clientWidth; document.body"
                           ".appendChild(p); });</script></body></html>");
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
  EXPECT_EQ(browser_check(dir, html), "images=12 broken=0 ");
  // The check can fail: a damaged image is reported by its alt text.
  std::string damaged = html;
  const auto p = damaged.find("base64,iVBOR");
  ASSERT_NE(p, std::string::npos);
  damaged.replace(p + 7, 5, "AAAAA");
  const std::string r = browser_check(dir, damaged);
  EXPECT_EQ(r.rfind("images=12 broken=1 loop_a: Tracks of ", 0), 0u) << r;
}

// Wide tables (ten algorithms, long calibration names) scroll in their own box, long warnings
// wrap, figures shrink: the page itself is never wider than the window, from a phone to a
// desktop.
TEST(ReportInBrowser, ThePageNeverScrollsSideways) {
  if (!std::filesystem::exists(kChromium))
    GTEST_SKIP() << kChromium << " is missing: install Debian's chromium package (marked test "
                 << "in share/apt-packages.txt) to check report.html in a real browser";
  test::TempDir dir;
  const std::string out = test::ReportBatch::get().copy_to(dir);
  write_report(out, render::RenderOptions{});  // 1280 px wide figures
  std::string html = test::read_bytes(out + "/report.html");
  // A warning with a long unbroken path, as users' files have.
  const auto li = html.find("<h3>loop_a</h3>");
  ASSERT_NE(li, std::string::npos);
  html.insert(li + 15, "<ul><li>" + std::string(300, 'x') + "</li></ul>");
  for (const int width_px : {390, 1400}) {
    const std::string r = width_check(dir, html, width_px);
    EXPECT_NE(r.find(" overflow=0 "), std::string::npos) << width_px << " px: " << r;
    // The frame's scroll bar, if any, takes up to 20 px of the viewport.
    const auto v = r.find("viewport=");
    ASSERT_NE(v, std::string::npos) << r;
    EXPECT_NEAR(std::stoi(r.substr(v + 9)), width_px, 20) << r;
  }
  // The check can fail: a table outside its box widens the page at phone width.
  std::string unboxed = html;
  for (auto p = unboxed.find("<div class=\"wide\">"); p != std::string::npos;
       p = unboxed.find("<div class=\"wide\">", p))
    unboxed.replace(p, 18, "<div>");
  const std::string r = width_check(dir, unboxed, 390);
  EXPECT_EQ(r.find(" overflow=0 "), std::string::npos) << r;
}

}  // namespace
}  // namespace spinpdr::report
