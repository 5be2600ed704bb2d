// Another run read back from its CSV (reference.hpp).
#include "reference.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "bad_input.hpp"
#include "io/csv.hpp"
#include "io/text.hpp"

namespace fs = std::filesystem;

namespace sph_cli {

Reference load_reference(const std::string& file, const std::string& flag) {
    const auto fail = [&](const std::string& why) {
        return BadInput(flag + " " + sph::printable(file) + ": " + why);
    };
    std::vector<sph::Column> columns;
    try {
        columns = sph::read_csv(file, sph::csv_limits);
    } catch (const std::runtime_error& e) {
        throw fail(e.what());
    }
    Reference ref;
    ref.label = "reference: " + fs::path(file).filename().string();
    const std::pair<const char*, sph::Quantity> names[] = {
        {"rho", sph::Quantity::rho}, {"v", sph::Quantity::v}, {"P", sph::Quantity::P}, {"eps", sph::Quantity::eps}};
    for (auto& c : columns) {
        if (c.name == "x") {
            ref.x = std::move(c.values);
            continue;
        }
        for (const auto& [name, q] : names)
            if (c.name == name && !ref.values.count(q)) ref.values[q] = std::move(c.values);
    }
    if (ref.x.empty() || !ref.values.count(sph::Quantity::rho)) throw fail("needs columns x and rho (as sph run --csv writes)");
    if (ref.x.size() < 2) throw fail("needs two rows at least");
    for (std::size_t k = 1; k < ref.x.size(); ++k)
        if (!(ref.x[k] > ref.x[k - 1])) throw fail("x must increase down the file (line " + std::to_string(k + 2) + ")");
    return ref;
}

Reference drawn(const Reference& r, std::size_t most, std::size_t bins) {
    if (r.x.size() <= most) return r;
    std::vector<std::size_t> keep;
    const double lo = r.x.front(), span = r.x.back() - r.x.front();
    for (std::size_t begin = 0; begin < r.x.size();) {
        const auto bin = [&](std::size_t k) { return std::min(bins - 1, std::size_t((r.x[k] - lo) / span * double(bins))); };
        std::size_t end = begin + 1;
        while (end < r.x.size() && bin(end) == bin(begin)) ++end;
        keep.push_back(begin);
        keep.push_back(end - 1);
        for (const auto& [q, values] : r.values) {
            const auto first = values.begin() + std::ptrdiff_t(begin), last = values.begin() + std::ptrdiff_t(end);
            keep.push_back(std::size_t(std::min_element(first, last) - values.begin()));
            keep.push_back(std::size_t(std::max_element(first, last) - values.begin()));
        }
        begin = end;
    }
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    Reference thin;
    thin.label = r.label;
    for (const std::size_t k : keep) thin.x.push_back(r.x[k]);
    for (const auto& [q, values] : r.values)
        for (const std::size_t k : keep) thin.values[q].push_back(values[k]);
    return thin;
}

double rho_at(const Reference& r, double x) {
    const auto it = std::lower_bound(r.x.begin(), r.x.end(), x);
    if (it == r.x.begin()) return r.values.at(sph::Quantity::rho).front();
    if (it == r.x.end()) return r.values.at(sph::Quantity::rho).back();
    const std::size_t k = std::size_t(it - r.x.begin());
    const auto& rho = r.values.at(sph::Quantity::rho);
    const double f = (x - r.x[k - 1]) / (r.x[k] - r.x[k - 1]);
    return rho[k - 1] + f * (rho[k] - rho[k - 1]);
}

}  // namespace sph_cli
