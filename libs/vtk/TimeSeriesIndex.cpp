#include "vtk/TimeSeriesIndex.hpp"

#include "core/AtomicFile.hpp"

#include "core/Error.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <sstream>
#include <system_error>

namespace mps::vtk {

namespace pt = boost::property_tree;

namespace {

scalar parseTime(const std::string& text, const std::filesystem::path& file)
{
    scalar value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, failed] = std::from_chars(text.data(), end, value);
    if (failed != std::errc{} || stop != end) {
        throw Error("bad time '" + text + "' in " + file.string() + "; expected a number");
    }
    return value;
}

std::string jsonQuoted(const std::string& text)
{
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            quoted += '\\';
        }
        quoted += c;
    }
    return quoted + '"';
}

std::string xmlQuoted(const std::string& text)
{
    std::string quoted = "\"";
    for (const char c : text) {
        switch (c) {
        case '&': quoted += "&amp;"; break;
        case '<': quoted += "&lt;"; break;
        case '>': quoted += "&gt;"; break;
        case '"': quoted += "&quot;"; break;
        default: quoted += c;
        }
    }
    return quoted + '"';
}

} // namespace

std::string roundTripNumber(scalar value)
{
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

TimeSeriesIndex::TimeSeriesIndex(std::filesystem::path folder, std::string name, std::string extension)
    : folder_(std::move(folder)), name_(std::move(name)), extension_(std::move(extension))
{
}

TimeSeriesIndex TimeSeriesIndex::read(std::filesystem::path folder, std::string name, std::string extension)
{
    TimeSeriesIndex index(std::move(folder), std::move(name), std::move(extension));
    if (std::filesystem::exists(index.seriesFile())) {
        index.readSeries();
    } else if (std::filesystem::exists(index.pvdFile())) {
        index.readPvd();
    }
    return index;
}

void TimeSeriesIndex::readSeries()
{
    const auto file = seriesFile();
    pt::ptree tree;
    try {
        pt::read_json(file.string(), tree);
        for (const auto& [key, item] : tree.get_child("files")) {
            insert(item.get<std::string>("name"), parseTime(item.get<std::string>("time"), file));
        }
    } catch (const pt::file_parser_error& bad) {
        throw Error("cannot parse the index: " + bad.message() +
                        "; expected ParaView's JSON file series",
                    {file.string(), static_cast<int>(bad.line())});
    } catch (const pt::ptree_error& bad) {
        throw Error("cannot read " + file.string() + ": " + bad.what() +
                    "; expected {\"files\": [{\"name\": ..., \"time\": ...}]}");
    }
}

void TimeSeriesIndex::readPvd()
{
    const auto file = pvdFile();
    pt::ptree tree;
    try {
        pt::read_xml(file.string(), tree);
        for (const auto& [key, item] : tree.get_child("VTKFile.Collection")) {
            if (key == "DataSet") {
                insert(item.get<std::string>("<xmlattr>.file"),
                       parseTime(item.get<std::string>("<xmlattr>.timestep"), file));
            }
        }
    } catch (const pt::file_parser_error& bad) {
        throw Error("cannot parse the index: " + bad.message() + "; expected a VTKFile Collection",
                    {file.string(), static_cast<int>(bad.line())});
    } catch (const pt::ptree_error& bad) {
        throw Error("cannot read " + file.string() + ": " + bad.what() +
                    "; expected <VTKFile><Collection><DataSet timestep=... file=.../>");
    }
}

void TimeSeriesIndex::insert(const std::string& file, scalar time)
{
    std::erase_if(entries_, [&](const TimeSeriesEntry& entry) {
        return entry.file == file || entry.time == time;
    });
    const auto later = std::ranges::upper_bound(entries_, time, {}, &TimeSeriesEntry::time);
    entries_.insert(later, TimeSeriesEntry{file, time});
}

void TimeSeriesIndex::removeMissing()
{
    std::erase_if(entries_, [&](const TimeSeriesEntry& entry) {
        return !std::filesystem::is_regular_file(folder_ / entry.file);
    });
}

void TimeSeriesIndex::write() const
{
    std::filesystem::create_directories(folder_);

    std::ostringstream series;
    series << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [";
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        series << (i == 0 ? "\n" : ",\n") << "    { \"name\" : " << jsonQuoted(entries_[i].file)
               << ", \"time\" : " << roundTripNumber(entries_[i].time) << " }";
    }
    series << "\n  ]\n}\n";
    writeFileAtomically(seriesFile(), series.str(), "VTK series index");

    std::ostringstream pvd;
    pvd << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& entry : entries_) {
        pvd << "    <DataSet timestep=\"" << roundTripNumber(entry.time)
            << "\" group=\"\" part=\"0\" file=" << xmlQuoted(entry.file) << "/>\n";
    }
    pvd << "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(pvdFile(), pvd.str(), "VTK collection");
}

} // namespace mps::vtk
