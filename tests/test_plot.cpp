// The figure renderer's checks (label plot): axis ticks, the GL context,
// reproducible bytes, markers where the data says and of the shape named,
// many markers at once, the text chunks, and the animated PNGs read back by
// our reader and by Debian's apngdis. Every lesson's figures go through it;
// tests/CMakeLists.txt links it twice where both back ends are installed
// (test_plot and test_plot_egl, or test_plot_osmesa), and each program
// writes into a folder of its own: the two may run at once.
#include <doctest/doctest.h>

#include <errno.h>   // program_invocation_short_name (GNU)
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "checks.hpp"
#include "figure_compare.hpp"
#include "io/atomic_file.hpp"
#include "plot/apng.hpp"
#include "plot/canvas.hpp"
#include "plot/figure.hpp"
#include "plot/png.hpp"

namespace {
// SPH_TEST_OUTPUT_DIR/PROGRAM: test_plot, test_plot_egl, ...
std::filesystem::path output_dir() {
    return std::filesystem::path(SPH_TEST_OUTPUT_DIR) / program_invocation_short_name;
}
}  // namespace

TEST_SUITE("plot") {

TEST_CASE("nice-number ticks and their labels") {
    const auto t = plot::nice_ticks(-0.55, 0.55, 7);
    REQUIRE(t.size() == 5);
    CHECK(t.front() == -0.4);
    CHECK(t.back() == 0.4);
    CHECK(plot::tick_label(t[2], t[1] - t[0]) == "0");
    CHECK(plot::tick_label(0.25, 0.05) == "0.25");
    CHECK(plot::tick_label(-1e-17, 0.5) == "0");
    CHECK(plot::nice_ticks(0.0, 1.0, 6) == std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
}

TEST_CASE("renderer: an impossible GL version gives a clear error, not a crash") {
    try {
        plot::Canvas::create(9, 9);
        FAIL("a 9.9 core profile context was made");
    } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()).find("cannot create an OpenGL 9.9 core profile context") != std::string::npos);
    }
}

TEST_CASE("renderer: the back end is the one the program was linked with") {
    // ctest says which (SPH_EXPECT_BACKEND: osmesa or egl, tests/CMakeLists.txt):
    // a program meant to check the other back end that drew with the
    // build's own would otherwise check nothing new.
    const char* expected = std::getenv("SPH_EXPECT_BACKEND");
    REQUIRE_MESSAGE(expected != nullptr, "SPH_EXPECT_BACKEND is not set (ctest sets it)");
    const std::string renderer = plot::Canvas::get().renderer();
    INFO("renderer: " << renderer);
    CHECK(sph::test::drawn_with(renderer, expected));
}

TEST_CASE("renderer: same figure, same bytes, and markers land where the data says") {
    plot::Figure fig(400, 300);
    auto& p = fig.add_panel("t", "x", "y");
    p.add(plot::markers("", {0.0, 1.0}, {0.0, 1.0}, plot::blue, 9.0f));
    p.x.min = p.y.min = -1.0;
    p.x.max = p.y.max = 2.0;
    const plot::Image a = plot::render(fig), b = plot::render(fig);
    CHECK(a.rgb == b.rgb);
    // Data (0, 0) is a third of the way along both axes of the plot area: find
    // the blue marker's centre by its colour and check it sits left of and
    // below the marker at (1, 1).
    double sx[2] = {0, 0}, sy[2] = {0, 0}, n[2] = {0, 0};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto* c = a.at(x, y);
            if (c[0] < 40 && c[1] > 90 && c[1] < 140 && c[2] > 150) {
                const int which = x < a.width / 2 ? 0 : 1;
                sx[which] += x; sy[which] += y; n[which] += 1;
            }
        }
    REQUIRE(n[0] > 30);
    REQUIRE(n[1] > 30);
    CHECK(n[0] == n[1]);                       // same size: nothing clipped
    CHECK(sx[0] / n[0] < sx[1] / n[1]);
    CHECK(sy[0] / n[0] > sy[1] / n[1]);        // image y grows downwards
}

TEST_CASE("animated PNG: every frame read back as written (by our reader and by apngdis), the first what a plain PNG reader sees") {
    // Three frames: a pattern; the same with a 7 x 5 block changed (the
    // file stores just that rectangle); the same again (nothing changed).
    plot::Image a(64, 48);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            auto* c = a.at(x, y);
            c[0] = std::uint8_t(4 * x), c[1] = std::uint8_t(5 * y), c[2] = std::uint8_t((x * y) % 251);
        }
    plot::Image b = a;
    for (int y = 30; y < 35; ++y)
        for (int x = 10; x < 17; ++x) b.at(x, y)[1] = 0;
    plot::Animation film;
    film.add(a);
    film.add(b);
    film.add(b);
    CHECK(film.frames() == 3);
    CHECK_THROWS_AS(film.add(plot::Image(10, 10)), std::runtime_error);   // another size

    const auto dir = output_dir() / "apng";
    std::filesystem::create_directories(dir);
    film.save(dir / "one.png", 80, 1500, {{"Test", "apng"}});
    film.save(dir / "two.png", 80, 1500, {{"Test", "apng"}});
    std::vector<int> delays;
    const std::vector<plot::Image> frames = plot::read_apng(dir / "one.png", &delays);
    REQUIRE(frames.size() == 3);
    CHECK(frames[0].rgb == a.rgb);
    CHECK(frames[1].rgb == b.rgb);
    CHECK(frames[2].rgb == b.rgb);
    CHECK(delays == std::vector<int>{80, 80, 1500});
    plot::PngText text;
    CHECK(plot::read_png(dir / "one.png", &text).rgb == a.rgb);
    CHECK(text["Test"] == "apng");
    // Deterministic, and the unchanged frames cost little: the file is
    // smaller than the first frame written twice.
    const auto size = std::filesystem::file_size(dir / "one.png");
    CHECK(size == std::filesystem::file_size(dir / "two.png"));
    plot::write_png(dir / "a.png", a);
    CHECK(size < 2 * std::filesystem::file_size(dir / "a.png"));

    // A decoder written by others reads the same three frames: Debian's
    // apngdis composes each frame as a player would and writes it as a PNG.
    REQUIRE_MESSAGE(std::string(SPH_APNGDIS) != "", "apngdis is not installed (bash .ci/setup installs it)");
    for (const char* f : {"frame1.png", "frame2.png", "frame3.png"}) std::filesystem::remove(dir / f);
    const std::string command = "cd '" + dir.string() + "' && '" SPH_APNGDIS "' one.png frame > apngdis.txt 2>&1";
    REQUIRE(std::system(command.c_str()) == 0);
    CHECK(plot::read_png(dir / "frame1.png").rgb == a.rgb);
    CHECK(plot::read_png(dir / "frame2.png").rgb == b.rgb);
    CHECK(plot::read_png(dir / "frame3.png").rgb == b.rgb);
}

TEST_CASE("renderer: the marker shapes are the shapes they are named") {
    // One large marker of each shape: its blue pixels, and its width in the
    // row a quarter of its height from the top, in the middle row, and a
    // quarter from the bottom.
    struct Ink { int pixels = 0, top = 0, middle = 0, bottom = 0; };
    auto ink = [](plot::Series::Shape shape) {
        plot::Figure fig(300, 300);
        auto& p = fig.add_panel("", "x", "y");
        p.add(plot::markers("", {0.0}, {0.0}, plot::blue, 41.0f));
        p.series.back().shape = shape;
        p.x.min = p.y.min = -1.0;
        p.x.max = p.y.max = 1.0;
        const plot::Image a = plot::render(fig);
        std::vector<int> width(a.height, 0);
        Ink k;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                const auto* c = a.at(x, y);
                if (c[0] < 40 && c[1] > 90 && c[1] < 140 && c[2] > 150) { ++width[y]; ++k.pixels; }
            }
        int y0 = 0, y1 = a.height - 1;
        while (y0 < a.height && width[y0] == 0) ++y0;
        while (y1 > 0 && width[y1] == 0) --y1;
        k.top = width[y0 + (y1 - y0) / 4];
        k.middle = width[(y0 + y1) / 2];
        k.bottom = width[y1 - (y1 - y0) / 4];
        return k;
    };
    using Shape = plot::Series::Shape;
    const Ink disc = ink(Shape::disc), square = ink(Shape::square), diamond = ink(Shape::diamond),
              up = ink(Shape::triangle_up), down = ink(Shape::triangle_down);
    // A disc of diameter ~41 covers ~1300 pixels: every shape a sizeable blob.
    for (const auto& k : {disc, square, diamond, up, down}) CHECK(k.pixels > 300);
    CHECK(disc.top == disc.bottom);        // symmetric top to bottom
    CHECK(square.top == square.bottom);
    CHECK(disc.top < disc.middle);         // a disc narrows towards its top ...
    CHECK(square.top == square.middle);    // ... a square does not
    CHECK(10 * diamond.top < 7 * diamond.middle);   // a diamond narrows linearly: about half at a quarter (a disc: 0.87)
    CHECK(up.bottom > 2 * up.top);         // up: wide base below
    CHECK(down.top > 2 * down.bottom);     // down: wide base above
    CHECK(std::abs(up.pixels - down.pixels) <= up.pixels / 20);   // the same triangle, flipped
}

TEST_CASE("renderer: 1e5 markers, and the parameters in a PNG text chunk") {
    // A particle plot at the size the later lessons can reach: every marker
    // drawn in one call. The markers fill a band; the image must show it.
    const int n = 100000;
    std::vector<double> x(n), y(n);
    for (int k = 0; k < n; ++k) {
        x[k] = double(k) / n;
        y[k] = 0.5 + 0.3 * std::sin(12.0 * x[k]);
    }
    plot::Figure fig(1200, 800);
    fig.metadata = {{"Parameters", "N=100000 test"}};
    fig.add_panel("1e5 markers", "x", "y").add(plot::markers("particles", x, y, plot::blue, 3.0f));
    const std::string path = (output_dir() / "markers_1e5.png").string();
    std::filesystem::create_directories(output_dir());
    plot::save_png(fig, path);
    plot::PngText text;
    const plot::Image image = plot::read_png(path, &text);
    CHECK(text["Parameters"] == "N=100000 test");
    long blue = 0;
    for (int yy = 0; yy < image.height; ++yy)
        for (int xx = 0; xx < image.width; ++xx) {
            const auto* c = image.at(xx, yy);
            if (c[0] < 40 && c[2] > 150) ++blue;
        }
    // A 3-pixel band along ~1100 pixels of curve, several times over for the
    // steep parts: at least 3000 pixels, and far less than the whole plot.
    CHECK(blue > 3000);
    CHECK(blue < image.width * image.height / 4);
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))   // renamed into place
        CHECK(e.path().filename().string().rfind(sph::temporary_prefix(path), 0) != 0);
}

}  // TEST_SUITE
