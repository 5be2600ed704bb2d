// Lesson 01 checks: the M4 kernel of eq. (10), its derivative, the renderer.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "figure_check.hpp"
#include "plot/apng.hpp"
#include "plot/canvas.hpp"
#include "plot/figure.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "plot/png.hpp"
#include "sph/kernel.hpp"

// The lesson's own kernel (lessons/01_kernel/kernel.cpp), what the lessons run.
using sph::plain::dW;
using sph::plain::W;

namespace {

// Composite Simpson's rule with `panels` panels on [a, b].
template <class F>
double simpson(F f, double a, double b, int panels) {
    const double d = (b - a) / panels;
    double s = f(a) + f(b);
    for (int k = 1; k < panels; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * d);
    return s * d / 3.0;
}

// sum_j dx W(j dx + offset, h): the density that a uniform lattice of unit
// density gives at a particle (offset 0).
double lattice_sum(double h_over_dx, double offset = 0.0) {
    const double dx = 1.0, h = h_over_dx * dx;
    double s = 0.0;
    for (int j = -10; j <= 10; ++j) s += dx * W(j * dx + offset, h);
    return s;
}

}  // namespace

TEST_SUITE("lesson01") {

TEST_CASE("(10) W integrates to one") {
    // Simpson's rule is exact for cubics, and W is a cubic on each of
    // [-2h,-h], [-h,0], [0,h], [h,2h]; integrating piece by piece leaves only
    // round-off, so 1e-14 is the tolerance. The misprinted branch (2 - q^3)
    // would integrate to 1/3, far outside it.
    for (double h : {0.01, 1.0, 3.7}) {
        double integral = 0.0;
        for (int piece = -2; piece < 2; ++piece)
            integral += simpson([h](double r) { return W(r, h); }, piece * h, (piece + 1) * h, 2);
        CHECK_RELATIVE(integral, 1.0, 1e-14);
    }
}

TEST_CASE("(10) W is non-negative, even, continuous, and zero from 2h on") {
    const double h = 0.7;
    for (int k = 0; k <= 3000; ++k) {
        const double r = 3.0 * h * k / 3000;
        CHECK(W(r, h) >= 0.0);
        CHECK(W(r, h) == W(-r, h));   // exactly: W sees only |r|
        if (r >= 2.0 * h) CHECK(W(r, h) == 0.0);
    }
    // Continuity at the branch joins q = 1 and q = 2: across 2e-13 h the
    // value may change by slope x step, 1e-13 / h, so 1e-12 of the peak
    // 2/(3h) is the tolerance. The printed (2 - q^3) would jump by 1/h at q = 2.
    for (double q : {1.0, 2.0}) CHECK_ABSOLUTE(W((q - 1e-13) * h, h), W((q + 1e-13) * h, h), 1e-12 * 2.0 / (3.0 * h));
    CHECK_RELATIVE(W(h, h), 1.0 / (6.0 * h), 1e-14);
}

TEST_CASE("dW/dr against a centred finite difference of W") {
    // (W(r + d) - W(r - d)) / 2d has error d^2 W'''/6 ~ 1e-12 / h^2 for
    // d = 1e-6 h, and round-off ~ 1e-16 / d ~ 1e-10 / h^2: a tolerance of
    // 1e-8 / h^2 covers both with room, and any slip in a coefficient of
    // dW is larger than 1e-3 / h^2.
    for (double h : {0.02, 1.0}) {
        const double d = 1e-6 * h;
        for (int k = -260; k <= 260; ++k) {
            const double r = 2.6 * h * k / 260 + 1e-3 * h;   // off the joins
            const double fd = (W(r + d, h) - W(r - d, h)) / (2.0 * d);
            CHECK(std::abs(dW(r, h) - fd) * h * h < 1e-8);
        }
    }
    CHECK(dW(0.0, 1.0) == 0.0);
    CHECK(dW(0.5, 1.0) == -dW(-0.5, 1.0));    // odd: equal and opposite pair forces
}

TEST_CASE("uniform lattice sum for h/dx = 1.2, 1.5, 2") {
    // The M4 sum over a unit-density lattice is not exactly one: the bias of
    // the worksheet notes, +0.18 % at 1.2 dx, +0.41 % at 1.5, none at 2. The
    // reference values have five decimals: half a unit of the last, 5e-6.
    CHECK_ABSOLUTE(lattice_sum(1.2), 1.00180, 5e-6);
    CHECK_ABSOLUTE(lattice_sum(1.5), 1.00412, 5e-6);
    // At h = 2 dx the sum is one to round-off (ten terms: 1e-12), at every
    // offset, not only at the particles.
    for (double offset : {0.0, 0.1, 0.25, 0.5}) CHECK_RELATIVE(lattice_sum(2.0, offset), 1.0, 1e-12);
}

TEST_CASE("(10) the solver's branch-free M4 is the lesson's two-branch W, and its dW") {
    // src/sph/kernel.hpp writes eq. (10) without branches, from 1/h, for the
    // vectorised pair loops: the same polynomial pieces, rounded otherwise,
    // so the two agree to a few ulps of the kernel's peak 2/(3h): 1e-14 of it.
    for (double h : {0.01, 1.0, 3.7})
        for (int k = -2600; k <= 2600; ++k) {
            const double r = 2.6 * h * k / 2600;
            CHECK(std::abs(sph::M4::W(r, 1.0 / h) - W(r, h)) <= 1e-14 * 2.0 / (3.0 * h));
            CHECK(std::abs(sph::M4::dW(r, 1.0 / h) - dW(r, h)) <= 1e-14 * 2.0 / (h * h));
        }
}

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

    const auto dir = std::filesystem::path(SPH_TEST_OUTPUT_DIR) / "apng";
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
    const std::string path = std::string(SPH_TEST_OUTPUT_DIR) + "/markers_1e5.png";
    std::filesystem::create_directories(SPH_TEST_OUTPUT_DIR);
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
    CHECK_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));   // renamed into place
}

TEST_CASE("a lesson run by hand writes into the build tree and leaves the committed figures alone") {
    // The book's exercises change a line and run the lesson: its figures must
    // not replace the expected ones that the figure checks compare against.
    namespace fs = std::filesystem;
    const fs::path committed = fs::path(SPH_FIGURES_DIR) / "lesson01_kernel.png";
    const auto before = fs::last_write_time(committed);
    const std::string command = "MESA_SHADER_CACHE_DISABLE=true '" SPH_LESSON_EXECUTABLE "' > /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    CHECK(fs::last_write_time(committed) == before);
    CHECK(fs::exists(fs::path(SPH_OUTPUT_DIR) / "lesson01_kernel.png"));
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures(SPH_LESSON_EXECUTABLE, "lesson01", {"lesson01_kernel.png", "lesson01_interpolant.png"});
}

}  // TEST_SUITE
