// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/GridFiles.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace marco::map
{
using core::InputError;
using core::quoteForMessage;
namespace fs = std::filesystem;

void ImageImportParams::validate() const
{
    core::requireParam(resolution_mm > 0, "resolution_mm", "must be positive");
    core::requireParam(occupied_thresh > 0 && occupied_thresh <= 1, "occupied_thresh",
                       "must be between 0 and 1");
    core::requireParam(free_thresh >= 0 && free_thresh < occupied_thresh, "free_thresh",
                       "must be between 0 and occupied_thresh");
}

namespace
{
constexpr std::size_t kMaxPixels = 200'000'000;

/** map_server's rule: darkness p = (255 - v) / 255 (or v / 255 negated); above occupied_thresh
 *  occupied, below free_thresh free, else unknown (trinary) or a scaled value (scale). */
GridPtr gridFromImage(const cv::Mat& image, double res, double ox, double oy, double occ_th,
                      double free_th, bool negate, RosMapMetadata::Mode mode)
{
    cv::Mat img8;
    if (image.depth() != CV_8U)
    {
        image.convertTo(img8, CV_8U, image.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
    }
    else
    {
        img8 = image;
    }
    const int w = img8.cols, h = img8.rows;
    auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>();
    grid->setSize(static_cast<float>(ox), static_cast<float>(ox + w * res), static_cast<float>(oy),
                  static_cast<float>(oy + h * res), static_cast<float>(res), 0.5f);
    const int gw = static_cast<int>(grid->getSizeX()), gh = static_cast<int>(grid->getSizeY());
    const int channels = img8.channels();
    for (int row = 0; row < h; ++row)
    {
        const int cy = h - 1 - row;  // image row 0 is the top of the map
        if (cy >= gh)
        {
            continue;
        }
        const std::uint8_t* px = img8.ptr<std::uint8_t>(row);
        for (int col = 0; col < w && col < gw; ++col)
        {
            const std::uint8_t* c = px + static_cast<std::ptrdiff_t>(col) * channels;
            const int colourChannels = channels == 4 ? 3 : (channels == 2 ? 1 : channels);
            double sum = 0;
            for (int k = 0; k < colourChannels; ++k)
            {
                sum += c[k];
            }
            const double v = sum / colourChannels;
            const bool transparent = (channels == 4 && c[3] == 0) || (channels == 2 && c[1] == 0);
            float pFree = 0.5f;
            if (!transparent)
            {
                if (mode == RosMapMetadata::Mode::Raw)
                {
                    pFree = v <= 100 ? static_cast<float>(1.0 - v / 100.0) : 0.5f;
                }
                else
                {
                    const double dark = negate ? v / 255.0 : (255.0 - v) / 255.0;
                    if (dark > occ_th)
                    {
                        pFree = 0.0f;
                    }
                    else if (dark < free_th)
                    {
                        pFree = 1.0f;
                    }
                    else if (mode == RosMapMetadata::Mode::Scale)
                    {
                        pFree = static_cast<float>(1.0 - (dark - free_th) / (occ_th - free_th));
                    }
                }
            }
            grid->setCell(col, cy, pFree);
        }
    }
    return grid;
}

cv::Mat readImage(const std::string& path)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
    {
        throw InputError(path, 0, "image file not found");
    }
    cv::Mat img;
    try
    {
        img = cv::imread(path, cv::IMREAD_UNCHANGED);
    }
    catch (const cv::Exception&)
    {
        img.release();
    }
    if (img.empty())
    {
        throw InputError(path, 0, "not an image this program can read (PNG, PGM, JPEG, BMP, TIFF)");
    }
    if (static_cast<std::size_t>(img.cols) * static_cast<std::size_t>(img.rows) > kMaxPixels)
    {
        throw InputError(path, 0, "the image is too large (more than 200 million pixels)");
    }
    return img;
}

/** map_saver's grey levels. */
cv::Mat gridToGrey(const mrpt::maps::COccupancyGridMap2D& grid, std::uint8_t freeValue)
{
    const int w = static_cast<int>(grid.getSizeX()), h = static_cast<int>(grid.getSizeY());
    cv::Mat img(h, w, CV_8UC1);
    for (int cy = 0; cy < h; ++cy)
    {
        auto* row = img.ptr<std::uint8_t>(h - 1 - cy);
        for (int cx = 0; cx < w; ++cx)
        {
            const double occ = 1.0 - grid.getCell(cx, cy);
            row[cx] = occ >= 0.65 ? 0 : (occ <= 0.196 ? freeValue : 205);
        }
    }
    return img;
}

void writeImage(const std::string& path, const cv::Mat& img)
{
    bool ok = false;
    try
    {
        ok = cv::imwrite(path, img);
    }
    catch (const cv::Exception& e)
    {
        throw std::runtime_error(path + ": cannot write the image: " + e.what());
    }
    if (!ok)
    {
        throw std::runtime_error(path + ": cannot write the image (unknown extension or no "
                                        "permission)");
    }
}

double yamlNumber(std::string_view v, const std::string& key, const std::string& path, int line)
{
    const auto d = core::parseDouble(core::trim(v));
    if (!d)
    {
        throw InputError(path, line, key + ": " + quoteForMessage(core::trim(v)) + " is not a number");
    }
    return *d;
}

std::string unquote(std::string_view v)
{
    v = core::trim(v);
    if (v.size() >= 2 && ((v.front() == '"' && v.back() == '"') || (v.front() == '\'' && v.back() == '\'')))
    {
        v = v.substr(1, v.size() - 2);
    }
    return std::string(v);
}
}  // namespace

RosMapMetadata parseRosYaml(std::string_view text, const std::string& path)
{
    RosMapMetadata m;
    bool hasImage = false, hasResolution = false, hasOrigin = false;
    for (const auto& l : core::contentLines(text, '#'))
    {
        const auto colon = l.text.find(':');
        if (colon == std::string_view::npos)
        {
            throw InputError(path, l.number,
                             "expected 'key: value', found " + quoteForMessage(l.text));
        }
        const std::string key(core::trim(l.text.substr(0, colon)));
        const std::string_view value = core::trim(l.text.substr(colon + 1));
        if (key == "image")
        {
            m.image = unquote(value);
            if (m.image.empty())
            {
                throw InputError(path, l.number, "image: the image file name is empty");
            }
            hasImage = true;
        }
        else if (key == "resolution")
        {
            m.resolution = yamlNumber(value, key, path, l.number);
            if (!(m.resolution > 0))
            {
                throw InputError(path, l.number, "resolution must be positive (metres per pixel)");
            }
            hasResolution = true;
        }
        else if (key == "origin")
        {
            if (value.size() < 2 || value.front() != '[' || value.back() != ']')
            {
                throw InputError(path, l.number,
                                 "origin must be a list [x, y, yaw], found " + quoteForMessage(value));
            }
            std::vector<double> xs;
            std::string_view inner = value.substr(1, value.size() - 2);
            while (true)
            {
                const auto comma = inner.find(',');
                xs.push_back(yamlNumber(inner.substr(0, comma), key, path, l.number));
                if (comma == std::string_view::npos)
                {
                    break;
                }
                inner = inner.substr(comma + 1);
            }
            if (xs.size() != 3)
            {
                throw InputError(path, l.number, "origin must have 3 numbers [x, y, yaw]");
            }
            m.origin_x = xs[0];
            m.origin_y = xs[1];
            m.origin_yaw = xs[2];
            hasOrigin = true;
        }
        else if (key == "negate")
        {
            const std::string v = unquote(value);
            if (v == "0" || v == "false")
            {
                m.negate = false;
            }
            else if (v == "1" || v == "true")
            {
                m.negate = true;
            }
            else
            {
                throw InputError(path, l.number, "negate must be 0 or 1, found " + quoteForMessage(v));
            }
        }
        else if (key == "occupied_thresh" || key == "free_thresh")
        {
            const double v = yamlNumber(value, key, path, l.number);
            if (v < 0 || v > 1)
            {
                throw InputError(path, l.number, key + " must be between 0 and 1");
            }
            (key == "occupied_thresh" ? m.occupied_thresh : m.free_thresh) = v;
        }
        else if (key == "mode")
        {
            const std::string v = unquote(value);
            if (v == "trinary")
            {
                m.mode = RosMapMetadata::Mode::Trinary;
            }
            else if (v == "scale")
            {
                m.mode = RosMapMetadata::Mode::Scale;
            }
            else if (v == "raw")
            {
                m.mode = RosMapMetadata::Mode::Raw;
            }
            else
            {
                throw InputError(path, l.number,
                                 "mode must be trinary, scale or raw, found " + quoteForMessage(v));
            }
        }
        // other keys are ignored, as map_server does
    }
    if (!hasImage || !hasResolution || !hasOrigin)
    {
        std::string missing;
        for (const auto& [has, name] : {std::pair{hasImage, "image"}, std::pair{hasResolution, "resolution"},
                                        std::pair{hasOrigin, "origin"}})
        {
            if (!has)
            {
                missing += (missing.empty() ? "" : ", ") + std::string(name);
            }
        }
        throw InputError(path, 0, "not a ROS map file: missing " + missing);
    }
    if (m.free_thresh >= m.occupied_thresh)
    {
        throw InputError(path, 0, "free_thresh must be lower than occupied_thresh");
    }
    const fs::path img(m.image);
    m.image_path = img.is_absolute() ? img.string() : (fs::path(path).parent_path() / img).string();
    return m;
}

GridPtr loadGridmap(const std::string& path)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
    {
        throw InputError(path, 0, "file not found");
    }
    mrpt::serialization::CSerializable::Ptr obj;
    try
    {
        mrpt::io::CFileGZInputStream f(path);
        auto a = mrpt::serialization::archiveFrom(f);
        obj = a.ReadObject();
    }
    catch (const std::exception& e)
    {
        std::string why = e.what();
        why = why.substr(0, why.find('\n'));
        throw InputError(path, 0, "not a readable MRPT gridmap (" + why + ")");
    }
    auto grid = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(obj);
    if (!grid)
    {
        throw InputError(path, 0,
                         std::string("holds a ") + (obj ? obj->GetRuntimeClass()->className : "nothing") +
                             ", not an occupancy grid map");
    }
    if (grid->getSizeX() == 0 || grid->getSizeY() == 0 || !(grid->getResolution() > 0))
    {
        throw InputError(path, 0, "the grid map is empty");
    }
    return grid;
}

void saveGridmap(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path)
{
    try
    {
        const bool gz = path.size() >= 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
        mrpt::io::CFileGZOutputStream f(path, mrpt::io::OpenMode::TRUNCATE, gz ? 6 : 0);
        auto a = mrpt::serialization::archiveFrom(f);
        a << grid;
    }
    catch (const std::exception& e)
    {
        throw std::runtime_error(path + ": cannot write the gridmap: " + e.what());
    }
}

GridPtr loadRosMap(const std::string& yaml_path, core::Diagnostics& warnings)
{
    const RosMapMetadata m = parseRosYaml(core::readFile(yaml_path), yaml_path);
    if (std::abs(m.origin_yaw) > 1e-9)
    {
        warnings.push_back(core::makeWarning(yaml_path, 0,
                                             "the origin's yaw is ignored (map_server ignores it "
                                             "too): the map is loaded unrotated"));
    }
    const cv::Mat img = readImage(m.image_path);
    return gridFromImage(img, m.resolution, m.origin_x, m.origin_y, m.occupied_thresh,
                         m.free_thresh, m.negate, m.mode);
}

void saveRosMap(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& yaml_path)
{
    const fs::path yaml(yaml_path);
    const std::string imageName = yaml.stem().string() + ".pgm";
    writeImage((yaml.parent_path() / imageName).string(), gridToGrey(grid, 254));
    std::ostringstream s;
    s << "image: " << imageName << "\n"
      << "resolution: " << core::formatNumber(grid.getResolution(), 6) << "\n"
      << "origin: [" << core::formatNumber(grid.getXMin(), 6) << ", "
      << core::formatNumber(grid.getYMin(), 6) << ", 0.0]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    core::writeFile(yaml_path, s.str());
}

GridPtr loadImageMap(const std::string& path, const ImageImportParams& params)
{
    params.validate();
    const cv::Mat img = readImage(path);
    return gridFromImage(img, mm2m(params.resolution_mm), mm2m(params.origin_x_mm),
                         mm2m(params.origin_y_mm), params.occupied_thresh, params.free_thresh,
                         params.negate, RosMapMetadata::Mode::Trinary);
}

void saveImageMap(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path)
{
    writeImage(path, gridToGrey(grid, 255));
}

}  // namespace marco::map
