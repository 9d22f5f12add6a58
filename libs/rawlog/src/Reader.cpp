// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Diagnostic.h>
#include <marco/rawlog/Rawlog.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace marco::rawlog
{
namespace
{
struct CutOff : std::runtime_error
{
    CutOff() : std::runtime_error("the rawlog ends inside a record") {}
};

/** The file, read only in full: MRPT's deserialisation takes a short read as data (and then
 *  allocated and read garbage on files cut in the middle of a record), so a short read
 *  throws here instead. Counts what it has read. */
class StrictInput final : public mrpt::io::CStream
{
public:
    explicit StrictInput(mrpt::io::CFileGZInputStream& in) : m_in(in) {}
    std::size_t Read(void* buffer, std::size_t count) override
    {
        const std::size_t got = m_in.Read(buffer, count);
        m_consumed += got;
        if (got < count)
        {
            throw CutOff();
        }
        return got;
    }
    std::size_t Write(const void*, std::size_t) override { throw std::logic_error("read-only"); }
    std::uint64_t Seek(std::int64_t, CStream::TSeekOrigin) override
    {
        throw std::logic_error("not seekable");
    }
    std::uint64_t getTotalBytesCount() const override { return m_in.getTotalBytesCount(); }
    std::uint64_t getPosition() const override { return m_consumed; }

private:
    mrpt::io::CFileGZInputStream& m_in;
    std::uint64_t m_consumed{0};
};
}  // namespace

ReadResult readRawlog(const std::string& path)
{
    if (!std::filesystem::is_regular_file(path))
    {
        throw core::InputError(path, 0, "file not found");
    }
    mrpt::io::CFileGZInputStream file;
    if (!file.open(path))
    {
        throw core::InputError(path, 0, "cannot open the rawlog");
    }
    ReadResult r;
    StrictInput strict(file);
    auto arch = mrpt::serialization::archiveFrom(strict);
    double first = std::numeric_limits<double>::quiet_NaN(), last = first;
    std::optional<mrpt::Clock::time_point> firstPoint, lastPoint;  //!< the stamps' span, exactly
    std::vector<std::pair<mrpt::Clock::time_point, Entry>> stamped;
    std::map<std::pair<std::string, std::string>, SensorStats> sensors;
    const auto add = [&](mrpt::Clock::time_point t, Entry e)
    {
        const double s = mrpt::Clock::toDouble(t);
        const std::string label = e.observation ? e.observation->sensorLabel : std::string();
        const std::string cls = e.observation ? e.observation->GetRuntimeClass()->className
                                              : e.action->GetRuntimeClass()->className;
        SensorStats& st = sensors[{label, cls}];
        ++st.count;
        if (t != mrpt::Clock::time_point{})
        {
            first = std::isnan(first) ? s : std::min(first, s);
            firstPoint = firstPoint ? std::min(*firstPoint, t) : t;
            lastPoint = lastPoint ? std::max(*lastPoint, t) : t;
            last = std::isnan(last) ? s : std::max(last, s);
            st.first = st.stamped == 0 ? s : std::min(st.first, s);
            st.last = st.stamped == 0 ? s : std::max(st.last, s);
            ++st.stamped;
        }
        stamped.emplace_back(t, std::move(e));
    };
    while (true)
    {
        mrpt::serialization::CSerializable::Ptr obj;
        const std::uint64_t recordStart = strict.getPosition();
        try
        {
            obj = arch.ReadObject();
        }
        catch (const std::exception&)
        {
            // nothing of a new record read: the clean end; else a cut-off or damaged record
            if (strict.getPosition() != recordStart)
            {
                r.error = path + ": the file ends inside a record (or is damaged) after " +
                          std::to_string(r.records) + " complete records; those are kept";
            }
            break;
        }
        if (!obj)
        {
            break;
        }
        ++r.records;
        ++r.counts[obj->GetRuntimeClass()->className];
        if (auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))
        {
            add(o->timestamp, Entry{0, o, nullptr});
        }
        else if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
        {
            for (const auto& member : *sf)
            {
                ++r.counts[member->GetRuntimeClass()->className];
                add(member->timestamp, Entry{0, member, nullptr});
            }
        }
        else if (auto ac = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj))
        {
            for (std::size_t k = 0; k < ac->size(); ++k)
            {
                const mrpt::obs::CAction::Ptr a = ac->get(k);
                ++r.counts[a->GetRuntimeClass()->className];
                add(a->timestamp, Entry{0, nullptr, a});
            }
        }
        else
        {
            r.error = path + ": record " + std::to_string(r.records) + " is a " +
                      obj->GetRuntimeClass()->className +
                      ", not an observation or an action; it is skipped";
        }
    }
    // times from the first timestamp, in the clock's own ticks (a UNIX time as a double is
    // only good to a quarter of a microsecond, which would jitter records stamped together);
    // an entry without one takes its predecessor's
    double previous = 0;
    for (auto& [t, e] : stamped)
    {
        e.time = t == mrpt::Clock::time_point{} || !firstPoint
                     ? previous
                     : std::chrono::duration<double>(t - *firstPoint).count();
        previous = e.time;
        r.entries.push_back(std::move(e));
    }
    r.duration = firstPoint ? std::chrono::duration<double>(*lastPoint - *firstPoint).count() : 0.0;
    r.first_time = std::isnan(first) ? 0 : first;
    r.last_time = std::isnan(last) ? 0 : last;
    for (auto& [key, st] : sensors)
    {
        st.label = key.first;
        st.class_name = key.second;
        r.sensors.push_back(std::move(st));
    }
    return r;
}

double SensorStats::rate() const
{
    return stamped >= 2 && last > first ? static_cast<double>(stamped - 1) / (last - first) : 0.0;
}

bool hasOdometry(const ReadResult& log)
{
    return std::any_of(
        log.entries.begin(), log.entries.end(),
        [](const Entry& e)
        {
            return std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(e.observation) ||
                   std::dynamic_pointer_cast<mrpt::obs::CActionRobotMovement2D>(e.action);
        });
}

}  // namespace marco::rawlog
