#include "core/TimeSelection.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

namespace mps {

namespace {

// OpenFOAM's instant::equal: the absolute tolerance SMALL of double precision.
constexpr scalar matchTolerance = 1e-15;

struct TimeRange {
    scalar lower = -std::numeric_limits<scalar>::infinity();
    scalar upper = std::numeric_limits<scalar>::infinity();
    bool single = false;  // a lone value, which must name an existing time
    std::string text;     // as the user wrote it, for messages

    bool contains(scalar t) const
    {
        return single ? std::abs(t - lower) < matchTolerance : lower <= t && t <= upper;
    }
};

std::optional<scalar> parseNumber(std::string_view text)
{
    scalar value = 0;
    const auto [last, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || last != text.data() + text.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

Error badSelection(const std::string& argument, const std::string& problem)
{
    return Error("-time '" + argument + "': " + problem);
}

// "0.1,0.2:0.5 1:" -> ranges; commas, semicolons and blanks separate them, as in OpenFOAM.
std::vector<TimeRange> parseRanges(const std::string& argument)
{
    std::vector<TimeRange> ranges;
    std::size_t start = 0;
    while (start < argument.size()) {
        const std::size_t stop = std::min(argument.find_first_of(",; \t", start), argument.size());
        const std::string_view item = std::string_view(argument).substr(start, stop - start);
        start = stop + 1;
        if (item.empty()) {
            continue;
        }
        std::string expected(1, '\'');
        expected.append(item).append("' is not a time or a range (expected e.g. 0.1, 0.2:0.5, :0.5 or 0.2:)");
        TimeRange range;
        range.text = item;
        const std::size_t colon = item.find(':');
        if (colon == std::string_view::npos) {
            const auto value = parseNumber(item);
            if (!value) {
                throw badSelection(argument, expected);
            }
            range.lower = range.upper = *value;
            range.single = true;
        } else {
            const std::string_view lower = item.substr(0, colon);
            const std::string_view upper = item.substr(colon + 1);
            if ((lower.empty() && upper.empty()) || upper.find(':') != std::string_view::npos) {
                throw badSelection(argument, expected);
            }
            if (!lower.empty()) {
                const auto value = parseNumber(lower);
                if (!value) {
                    throw badSelection(argument, expected);
                }
                range.lower = *value;
            }
            if (!upper.empty()) {
                const auto value = parseNumber(upper);
                if (!value) {
                    throw badSelection(argument, expected);
                }
                range.upper = *value;
            }
            if (range.lower > range.upper) {
                throw badSelection(argument, "the range '" + std::string(item) +
                                                 "' is empty (its start is after its end)");
            }
        }
        ranges.push_back(range);
    }
    if (ranges.empty()) {
        throw badSelection(argument, "no time or range given");
    }
    return ranges;
}

// "0 0.1 0.2", shortened in the middle for cases with many time folders.
std::string listTimes(const std::vector<TimeDirectory>& times)
{
    if (times.empty()) {
        return "none";
    }
    constexpr std::size_t shown = 5;
    std::string list;
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (times.size() > 3 * shown && i == shown) {
            list += " ... (" + std::to_string(times.size() - 2 * shown) + " more)";
            i = times.size() - shown - 1;
            continue;
        }
        list += (list.empty() ? "" : " ") + times[i].name;
    }
    return list;
}

} // namespace

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& available,
                                       const TimeSelectionOptions& options)
{
    const bool selectAll = options.time.empty() && !options.latestTime;
    std::vector<bool> selected(available.size(), selectAll);
    std::vector<bool> explicitly(available.size(), false);

    if (!options.time.empty()) {
        for (const TimeRange& range : parseRanges(options.time)) {
            bool matched = false;
            for (std::size_t i = 0; i < available.size(); ++i) {
                if (range.contains(available[i].value)) {
                    selected[i] = true;
                    explicitly[i] = explicitly[i] || range.single;
                    matched = true;
                }
            }
            if (range.single && !matched) {
                throw badSelection(options.time, "there is no time folder for time " + range.text +
                                                     "; available times: " + listTimes(available));
            }
        }
    }
    if (options.latestTime && !available.empty()) {
        selected.back() = true;
    }
    if (options.noZero) {
        for (std::size_t i = 0; i < available.size(); ++i) {
            if (available[i].value == 0 && !explicitly[i]) {
                selected[i] = false;
            }
        }
    }

    std::vector<TimeDirectory> result;
    for (std::size_t i = 0; i < available.size(); ++i) {
        if (selected[i]) {
            result.push_back(available[i]);
        }
    }
    return result;
}

std::vector<TimeDirectory> selectCaseTimes(const Case& simulationCase, const TimeSelectionOptions& options)
{
    const auto available = simulationCase.times();
    if (available.empty()) {
        throw Error("no time folders in case " + simulationCase.root().string());
    }
    auto selected = selectTimes(available, options);
    if (selected.empty()) {
        throw Error("no time folder of case " + simulationCase.root().string() +
                    " matches the time selection");
    }
    return selected;
}

} // namespace mps
