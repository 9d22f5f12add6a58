// SPDX-License-Identifier: BSD-3-Clause
// Grid files against hostile input: gridmaps whose header lies, gzip bombs, truncated files;
// ROS YAML values out of range; images whose header claims a huge size (refused before
// decoding); image sizes read from the headers of every format.
#include "TestUtil.h"

#include <marco/map/GridFiles.h>
#include <marco/map/ImageProbe.h>
#include <marco/map/Limits.h>
#include <marco/map/MapLoader.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <cstring>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
/** A grid serialized as MRPT writes it, with the offset of size_x in the header. */
struct Serialized
{
    std::vector<std::uint8_t> bytes;
    std::size_t sizes_at{0};  //!< size_x, size_y, x_min, x_max, y_min, y_max, resolution
    std::size_t cells_at{0};
};

Serialized serialize(const mrpt::maps::COccupancyGridMap2D& g)
{
    mrpt::io::CMemoryStream m;
    mrpt::serialization::archiveFrom(m) << g;
    Serialized s;
    const auto* data = static_cast<const std::uint8_t*>(m.getRawBufferData());
    s.bytes.assign(data, data + m.getTotalBytesCount());
    const std::size_t nameLength = s.bytes[0] & 0x7f;
    s.sizes_at = 1 + nameLength + 1 + 1;  // name, version, bits per cell
    s.cells_at = s.sizes_at + 28;
    return s;
}

mrpt::maps::COccupancyGridMap2D randomGrid(float side_m, unsigned seed)
{
    mrpt::maps::COccupancyGridMap2D g(0.0f, side_m, 0.0f, side_m, 0.05f);
    std::mt19937 rng(seed);
    for (unsigned y = 0; y < g.getSizeY(); ++y)
    {
        for (unsigned x = 0; x < g.getSizeX(); ++x)
        {
            g.setCell(static_cast<int>(x), static_cast<int>(y), (rng() % 3) * 0.5f);
        }
    }
    return g;
}

void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v)
{
    std::memcpy(&b[at], &v, 4);
}
void putFloat(std::vector<std::uint8_t>& b, std::size_t at, float v)
{
    std::memcpy(&b[at], &v, 4);
}

void writePlain(const std::string& path, const std::vector<std::uint8_t>& bytes)
{
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

/** Writes bytes gzip-compressed, then `zeros` more zero bytes. */
void writeGz(const std::string& path, const std::vector<std::uint8_t>& bytes, std::size_t zeros = 0)
{
    mrpt::io::CFileGZOutputStream f(path, mrpt::io::OpenMode::TRUNCATE, 1);
    f.Write(bytes.data(), bytes.size());
    const std::vector<std::uint8_t> block(1 << 20, 0);
    for (std::size_t left = zeros; left > 0;)
    {
        const std::size_t n = std::min(left, block.size());
        f.Write(block.data(), n);
        left -= n;
    }
}

std::string gridmapError(const std::string& path)
{
    const LoadResult r = loadMap(path);
    EXPECT_FALSE(r.ok()) << path;
    return r.ok() ? std::string() : r.error->str();
}

std::string be32(std::uint32_t v)
{
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}

/** A PNG signature and IHDR chunk claiming w x h pixels, and nothing decodable after it. */
std::string pngHeader(std::uint32_t w, std::uint32_t h)
{
    return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(w) + be32(h) +
           std::string("\x08\x00\x00\x00\x00", 5) + be32(0) + std::string(64, '\0');
}
}  // namespace

TEST(GridmapLimits, ALyingHeaderIsRefusedBeforeAllocating)
{
    TempDir dir("gridmap_lying");
    Serialized s = serialize(randomGrid(1.0f, 1));
    put32(s.bytes, s.sizes_at, 60000);
    put32(s.bytes, s.sizes_at + 4, 60000);
    putFloat(s.bytes, s.sizes_at + 12, 0.0f + 60000 * 0.05f);  // x_max
    putFloat(s.bytes, s.sizes_at + 20, 0.0f + 60000 * 0.05f);  // y_max
    writeGz(dir.file("big.gridmap.gz"), s.bytes);
    const std::string e = gridmapError(dir.file("big.gridmap.gz"));
    EXPECT_TRUE(contains(e, "claims 60000 x 60000 cells, more than the limit of 200000000")) << e;

    // sizes that disagree with the bounds (MRPT allocates from the bounds)
    Serialized t = serialize(randomGrid(1.0f, 1));
    putFloat(t.bytes, t.sizes_at + 12, 3000.0f);
    writePlain(dir.file("inconsistent.gridmap"), t.bytes);
    const std::string f = gridmapError(dir.file("inconsistent.gridmap"));
    EXPECT_TRUE(contains(f, "header is inconsistent")) << f;

    Serialized u = serialize(randomGrid(1.0f, 1));
    putFloat(u.bytes, u.sizes_at + 24, -0.05f);
    writePlain(dir.file("negative.gridmap"), u.bytes);
    EXPECT_TRUE(contains(gridmapError(dir.file("negative.gridmap")), "impossible bounds"));

    // size_x 0 with bounds narrower than half a cell: 0 x 4e9 cells passed the product check,
    // and the reader sized a buffer for one column of 4e9 cells
    Serialized z = serialize(randomGrid(1.0f, 1));
    put32(z.bytes, z.sizes_at, 0);
    put32(z.bytes, z.sizes_at + 4, 4000000000u);
    putFloat(z.bytes, z.sizes_at + 8, 0.0f);     // x_min
    putFloat(z.bytes, z.sizes_at + 12, 0.01f);   // x_max: under half a 0.05 m cell
    putFloat(z.bytes, z.sizes_at + 16, 0.0f);    // y_min
    putFloat(z.bytes, z.sizes_at + 20, 2.0e8f);  // y_max: 4e9 cells
    writePlain(dir.file("zero_wide.gridmap"), z.bytes);
    const std::string g = gridmapError(dir.file("zero_wide.gridmap"));
    EXPECT_TRUE(contains(g, "impossible bounds") || contains(g, "more than the limit")) << g;
}

TEST(GridmapLimits, AGzipBombIsNotDecompressedWhole)
{
    TempDir dir("gridmap_bomb");
    // a valid little grid followed by 64 MiB of zeros (the file is about 64 KB)
    writeGz(dir.file("bomb.gridmap.gz"), serialize(randomGrid(0.5f, 2)).bytes, 64u << 20);
    EXPECT_LT(std::filesystem::file_size(dir.file("bomb.gridmap.gz")), 1u << 20);
    const std::string e = gridmapError(dir.file("bomb.gridmap.gz"));
    EXPECT_TRUE(contains(e, "more data follows the gridmap than its header accounts for")) << e;
    // nothing but zeros
    writeGz(dir.file("zeros.gridmap.gz"), {}, 64u << 20);
    EXPECT_TRUE(
        contains(gridmapError(dir.file("zeros.gridmap.gz")), "not a readable MRPT gridmap"));
}

TEST(GridmapLimits, TruncatedFilesAreRefusedWithAReason)
{
    TempDir dir("gridmap_truncated");
    const Serialized s = serialize(randomGrid(10.0f, 3));  // 200 x 200 cells
    // uncompressed: cut inside the cells, and inside the header
    writePlain(dir.file("cells.gridmap"),
               std::vector<std::uint8_t>(s.bytes.begin(), s.bytes.begin() + s.cells_at + 1000));
    EXPECT_TRUE(contains(gridmapError(dir.file("cells.gridmap")),
                         "the file ends before its 200 x 200 cells (truncated?)"));
    writePlain(dir.file("header.gridmap"),
               std::vector<std::uint8_t>(s.bytes.begin(), s.bytes.begin() + s.sizes_at + 5));
    EXPECT_TRUE(contains(gridmapError(dir.file("header.gridmap")), "inside the gridmap's header"));
    // compressed, then cut in the middle of the gzip stream
    writeGz(dir.file("whole.gridmap.gz"), s.bytes);
    const std::string gz = core::readFile(dir.file("whole.gridmap.gz"), false);
    dir.write("cut.gridmap.gz", gz.substr(0, gz.size() / 2));
    const std::string e = gridmapError(dir.file("cut.gridmap.gz"));
    EXPECT_TRUE(contains(e, "truncated")) << e;
    // the whole file still loads, cell for cell
    const GridPtr back = loadGridmap(dir.file("whole.gridmap.gz"));
    EXPECT_EQ(back->getSizeX(), 200u);
    EXPECT_EQ(back->getRawMap(), randomGrid(10.0f, 3).getRawMap());
}

TEST(GridmapLimits, ALyingVectorLengthAfterTheCellsIsRefused)
{
    TempDir dir("gridmap_owa");
    const mrpt::maps::COccupancyGridMap2D g = randomGrid(1.0f, 4);
    Serialized s = serialize(g);
    const std::size_t owa = s.cells_at + g.getSizeX() * g.getSizeY() + 78;
    put32(s.bytes, owa, 0xFFFFFFFFu);  // MRPT would allocate 16 GB for it
    writePlain(dir.file("owa.gridmap"), s.bytes);
    const std::string e = gridmapError(dir.file("owa.gridmap"));
    EXPECT_TRUE(contains(e, "options after the cells are damaged")) << e;
}

// A header's size_x may be a cell off its bounds (MRPT sizes the grid from the bounds, and
// reads that many cells): the options after the cells are found where MRPT reads them.
TEST(GridmapLimits, TheOptionsAreFoundAfterTheCellsMrptReadsNotTheHeadersCount)
{
    TempDir dir("gridmap_size_off");
    const mrpt::maps::COccupancyGridMap2D g = randomGrid(1.0f, 5);
    Serialized s = serialize(g);
    put32(s.bytes, s.sizes_at, g.getSizeX() - 1);  // one column fewer than the bounds make
    writePlain(dir.file("off.gridmap"), s.bytes);
    const GridPtr loaded = loadGridmap(dir.file("off.gridmap"));
    ASSERT_TRUE(loaded);
    EXPECT_EQ(loaded->getSizeX(), g.getSizeX());
    EXPECT_EQ(loaded->getSizeY(), g.getSizeY());
    // and a lying vector length is still caught there
    const std::size_t owa = s.cells_at + g.getSizeX() * g.getSizeY() + 78;
    put32(s.bytes, owa, 0x40000000u);
    writePlain(dir.file("off_owa.gridmap"), s.bytes);
    EXPECT_TRUE(
        contains(gridmapError(dir.file("off_owa.gridmap")), "options after the cells are damaged"));
}

TEST(RosYamlLimits, ResolutionAndOriginOutOfRangeNameTheLine)
{
    auto error = [](const std::string& resolution, const std::string& origin)
    {
        return errorOf(
            [&]
            {
                parseRosYaml(
                    "image: m.pgm\nresolution: " + resolution + "\norigin: " + origin + "\n",
                    "m.yaml");
            });
    };
    for (const char* bad : {"1e-12", "1e30", "0", "0.00009", "10.5"})
    {
        const core::Diagnostic d = error(bad, "[0, 0, 0]");
        EXPECT_EQ(d.line, 2) << bad;
        EXPECT_TRUE(contains(d.message, "is outside 0.0001 to 10 (metres per pixel)")) << d.message;
    }
    for (const char* bad : {"[1e30, 0, 0]", "[0, -100001, 0]"})
    {
        const core::Diagnostic d = error("0.05", bad);
        EXPECT_EQ(d.line, 3) << bad;
        EXPECT_TRUE(contains(d.message, "more than 100 km")) << d.message;
    }
    EXPECT_NO_THROW(
        parseRosYaml("image: m.pgm\nresolution: 10\norigin: [-100000, 100000, 0]\n", "m"));
}

TEST(RosYamlLimits, AMapTooFarFromTheOriginForFloatBoundsIsBadInput)
{
    TempDir dir("ros_far");
    cv::imwrite(dir.file("m.pgm"), cv::Mat(10, 10, CV_8UC1, cv::Scalar(255)));
    dir.write("m.yaml", "image: m.pgm\nresolution: 0.01\norigin: [90000.0, 0.0, 0.0]\n");
    const LoadResult r = loadMap(dir.file("m.yaml"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->line, 3);
    EXPECT_TRUE(contains(r.error->message, "too far from (0, 0) for its resolution"))
        << r.error->str();
    dir.write("near.yaml", "image: m.pgm\nresolution: 0.01\norigin: [9000.0, 0.0, 0.0]\n");
    EXPECT_TRUE(loadMap(dir.file("near.yaml")).ok());
}

TEST(ImageLimits, AHugeImageIsRefusedFromItsHeaderBeforeDecoding)
{
    TempDir dir("image_huge");
    dir.write("huge.png", pngHeader(30000, 30000));
    dir.write("m.yaml", "image: huge.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
    for (const std::string& file : {std::string("m.yaml"), std::string("huge.png")})
    {
        const LoadResult r = loadMap(dir.file(file));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error->file, dir.file("huge.png"));
        EXPECT_TRUE(contains(r.error->message,
                             "its header says 30000 x 30000 pixels, more than "
                             "the limit of 200000000 (refused before decoding)"))
            << r.error->str();
    }
    // a header at the limit is read past, and its undecodable body refused in our words
    dir.write("small.png", pngHeader(100, 100));
    const LoadResult r = loadMap(dir.file("small.png"));
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(contains(r.error->message, "not an image this program can read")) << r.error->str();
}

TEST(ImageProbe, ReadsTheSizeOfEveryFormatOpenCvWrites)
{
    TempDir dir("probe");
    const cv::Mat grey(23, 37, CV_8UC1, cv::Scalar(128)),
        colour(23, 37, CV_8UC3, cv::Scalar(1, 2, 3));
    const struct
    {
        const char* prefix;
        const cv::Mat& image;
        std::vector<const char*> extensions;
    } cases[] = {{"g", grey, {".png", ".pgm", ".pbm", ".bmp", ".jpg", ".tif", ".tiff"}},
                 {"c", colour, {".png", ".ppm", ".bmp", ".jpg", ".tif"}}};
    for (const auto& c : cases)
    {
        for (const char* ext : c.extensions)
        {
            const std::string path = dir.file(std::string(c.prefix) + ext);
            ASSERT_TRUE(cv::imwrite(path, c.image)) << path;
            const auto size = probeImageSize(path);
            ASSERT_TRUE(size) << path;
            EXPECT_EQ(size->width, 37u) << path;
            EXPECT_EQ(size->height, 23u) << path;
        }
    }
}

TEST(ImageProbe, HeadersWrittenByHand)
{
    // PNM with comments between the fields
    auto pnm = probeImageSizeOfBytes("P5\n# a comment\n640 # width\n480\n255\n");
    ASSERT_TRUE(pnm);
    EXPECT_EQ(pnm->width, 640u);
    EXPECT_EQ(pnm->height, 480u);
    // BMP stored top-down (negative height)
    std::string bmp = "BM" + std::string(12, '\0') + std::string("\x28\0\0\0", 4) +
                      std::string("\x10\0\0\0", 4) + std::string("\xF8\xFF\xFF\xFF", 4);
    auto b = probeImageSizeOfBytes(bmp);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->width, 16u);
    EXPECT_EQ(b->height, 8u);
    // big-endian TIFF whose IFD comes after the pixels, width as LONG, height as SHORT
    std::string tiff = std::string("MM\0*", 4) + be32(16) + std::string(8, 'p') +
                       std::string("\0\2", 2) + std::string("\x01\x00\x00\x04", 4) + be32(1) +
                       be32(70000) + std::string("\x01\x01\x00\x03", 4) + be32(1) +
                       std::string("\x01\x2c\0\0", 4);
    auto t = probeImageSizeOfBytes(tiff);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->width, 70000u);
    EXPECT_EQ(t->height, 300u);
    // JPEG: an APP1 segment and fill bytes before the frame header
    std::string jpeg = std::string(
                           "\xFF\xD8\xFF\xE1\x00\x06"
                           "abcd"
                           "\xFF\xFF\xC2\x00\x0B\x08",
                           16) +
                       std::string("\x01\x90\x02\x58", 4) + std::string(8, '\0');
    auto j = probeImageSizeOfBytes(jpeg);
    ASSERT_TRUE(j);
    EXPECT_EQ(j->width, 600u);
    EXPECT_EQ(j->height, 400u);
    // damaged or unknown
    EXPECT_FALSE(probeImageSizeOfBytes(""));
    EXPECT_FALSE(probeImageSizeOfBytes("GIF89a...."));
    EXPECT_FALSE(probeImageSizeOfBytes(std::string("\x89PNG\r\n\x1a\n", 8) + "short"));
    EXPECT_FALSE(probeImageSizeOfBytes("P5\n640\n"));
    EXPECT_FALSE(probeImageSizeOfBytes(std::string("\xFF\xD8\xFF\xDA\x00\x02", 6)));
    EXPECT_FALSE(probeImageSizeOfBytes(std::string("II*\0\xFF\xFF\xFF\x7F", 8)));
    EXPECT_FALSE(probeImageSizeOfBytes(pngHeader(0, 10)));
}
