#include "dem/app/Decomposition.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/app/ContactLawSelection.hpp"
#include "dem/app/SceneIO.hpp"
#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/vtkio/Collection.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <ostream>
#include <regex>
#include <set>
#include <sstream>

namespace dem::app {

namespace fs = std::filesystem;
using caseio::Dictionary;
using caseio::InputError;
using caseio::Range;

int Decomposition::of(Eigen::Vector3d const& wrapped) const {
    int cell[2] = {0, 0};
    for (int d = 0; d < 2; ++d) {
        if (n[static_cast<std::size_t>(d)] == 1) continue;  // not cut (an open direction may have no width)
        double const at = std::floor((wrapped[d] - lower[d]) / width[d]);
        cell[d] = static_cast<int>(std::clamp(at, 0.0, static_cast<double>(n[d] - 1)));
    }
    return cell[0] + n[0] * cell[1];
}

namespace {

/// The gap between [lo, hi) and [lo2, hi2) along a direction of period `period` (0: open),
/// through the nearest periodic image.
double gapBetween(double lo, double hi, double lo2, double hi2, double period) {
    auto const gap = [&](double shift) { return std::max({0.0, lo2 + shift - hi, lo - (hi2 + shift)}); };
    double g = gap(0.0);
    if (period > 0.0) g = std::min({g, gap(period), gap(-period)});
    return g;
}

}  // namespace

std::pair<double, double> Decomposition::span(int k, int d) const {
    auto const D = static_cast<std::size_t>(d);
    double const lo = lower[D] + (d == 0 ? k % n[0] : k / n[0]) * width[D];
    return {lo, lo + width[D]};
}

std::vector<int> Decomposition::within(Eigen::Vector3d const& wrapped, Box const& box, double reach) const {
    int const own = of(wrapped);
    double const period[2] = {box.periodX, box.periodY};
    std::vector<int> found;
    for (int k = 0; k < subdomains; ++k) {
        if (k == own) continue;
        // The distance from the position to the region in x and in y.
        double squared = 0.0;
        for (int d = 0; d < 2; ++d) {
            auto const [lo, hi] = span(k, d);
            double const gap = gapBetween(lo, hi, wrapped[d], wrapped[d], period[d]);
            squared += gap * gap;
        }
        if (squared < reach * reach) found.push_back(k);
    }
    return found;
}

std::vector<int> Decomposition::neighboursOf(int k, Box const& box, double reach) const {
    double const period[2] = {box.periodX, box.periodY};
    std::vector<int> found;
    for (int m = 0; m < subdomains; ++m) {
        if (m == k) continue;
        double squared = 0.0;
        for (int d = 0; d < 2; ++d) {
            if (n[static_cast<std::size_t>(d)] == 1) continue;  // not cut: the same span
            auto const [lo, hi] = span(k, d);
            auto const [lo2, hi2] = span(m, d);
            double const gap = gapBetween(lo, hi, lo2, hi2, period[d]);
            squared += gap * gap;
        }
        if (squared < reach * reach) found.push_back(m);
    }
    return found;
}

GhostCounts countGhosts(Decomposition const& cut, ParticleArrays const& grains, Box const& box, double reach) {
    auto const count = static_cast<std::size_t>(cut.subdomains);
    GhostCounts c{std::vector<Index>(count, 0), std::vector<Index>(count, 0), {}};
    std::vector<std::set<int>> from(count);
    for (Index i = 0; i < grains.size(); ++i) {
        Eigen::Vector3d const r = box.wrap(grains.position.col(i));
        int const own = cut.of(r);
        ++c.own[static_cast<std::size_t>(own)];
        for (int const k : cut.within(r, box, reach)) {
            ++c.ghosts[static_cast<std::size_t>(k)];
            from[static_cast<std::size_t>(k)].insert(own);
        }
    }
    for (auto const& f : from) c.sources.push_back(static_cast<int>(f.size()));
    return c;
}

fs::path processorDir(caseio::CaseDirectory const& run, int k) { return run.root() / ("processor" + std::to_string(k)); }

double interactionReach(caseio::CaseDirectory const& run, ControlSettings const& control, ParticleArrays const& grains) {
    std::ostringstream quiet;  // the settings' notes belong to the solver's run, not here
    GranularProperties const granular = readGranularProperties(run, quiet);
    CapillaryProperties const capillary = readCapillaryProperties(run, sampleMeans(grains).meanDiameter, quiet);
    double const skin = control.skinFactor * 2.0 * grains.radius.minCoeff();
    return interactionRange(granular, capillary, grains.radius.maxCoeff()) + skin;
}

Decomposition readDecomposition(caseio::CaseDirectory const& run, Box const& box, ParticleArrays const& grains,
                                double reach, std::ostream& log) {
    Dictionary const d = run.systemDict("decomposeParDict");
    Decomposition c;
    c.subdomains = static_cast<int>(d.integer("numberOfSubdomains", Range::closed(1, 1 << 20)));
    d.choice("method", {"simple"});
    Dictionary const& coeffs = d.isSubDict("simpleCoeffs") ? d.subDict("simpleCoeffs") : d;
    std::vector<double> const counts = coeffs.scalarList("n");
    if (counts.size() != 3) {
        throw coeffs.errorAt("n", "'n' needs 3 counts (nx ny 1), found " + std::to_string(counts.size()));
    }
    for (double const k : counts) {
        if (!(k >= 1.0) || k != std::floor(k) || k > (1 << 20)) {
            throw coeffs.errorAt("n", "'n' needs whole counts >= 1, found " + coeffs.valueText("n"));
        }
    }
    if (counts[2] != 1.0) {
        throw coeffs.errorAt("n", "'n' cuts z in " + coeffs.valueText("n") +
                                      ": the chute is cut across and along the flow only; its third count must be 1");
    }
    c.n = {static_cast<int>(counts[0]), static_cast<int>(counts[1])};
    if (static_cast<long long>(c.n[0]) * c.n[1] != c.subdomains) {
        throw d.errorAt("numberOfSubdomains", "'numberOfSubdomains' " + std::to_string(c.subdomains) + " is not nx ny = " +
                                                  std::to_string(c.n[0]) + " x " + std::to_string(c.n[1]) + " (" +
                                                  coeffs.name() + ", n)");
    }
    double const period[2] = {box.periodX, box.periodY};
    char const* const axis[2] = {"x", "y"};
    for (int a = 0; a < 2; ++a) {
        double lo = 0.0, length = period[a];
        if (!(period[a] > 0.0)) {  // an open direction: the grains' extent
            lo = grains.position.row(a).minCoeff();
            length = grains.position.row(a).maxCoeff() - lo;
        }
        c.lower[static_cast<std::size_t>(a)] = lo;
        c.width[static_cast<std::size_t>(a)] = length / c.n[static_cast<std::size_t>(a)];
        if (c.n[static_cast<std::size_t>(a)] > 1 && !(c.width[static_cast<std::size_t>(a)] >= reach)) {
            std::ostringstream m;
            m.precision(4);
            m << "n " << coeffs.valueText("n") << " cuts the " << (period[a] > 0.0 ? "period" : "grains' extent") << " in "
              << axis[a] << " (" << length << " m) into subdomains " << c.width[static_cast<std::size_t>(a)]
              << " m wide, narrower than the interaction range plus the skin (" << reach << " m); use at most "
              << std::max(1, static_cast<int>(length / reach)) << " in " << axis[a];
            throw coeffs.errorAt("n", m.str());
        }
    }
    d.warnUnknown(log, {"simpleCoeffs"});
    return c;
}

namespace {

struct Frame {
    caseio::TimeFolder folder;
    vtkio::ParticleFrame grains;
    std::optional<vtkio::ContactFrame> contacts;
};

/// A time folder; `ownGrains`: each pair's grains must be in its particles.vtp (a processor's
/// pairs may name grains of its neighbours: checked once they are merged).
Frame readFrame(caseio::TimeFolder const& folder, std::string const& label, bool ownGrains = true) {
    Frame f{folder, {}, std::nullopt};
    fs::path const particles = folder.path / "particles.vtp";
    if (!fs::exists(particles)) throw InputError(label + "/particles.vtp: missing");
    f.grains = vtkio::readParticles(particles);
    if (fs::exists(folder.path / "contacts.vtp")) {
        f.contacts = vtkio::readContactsFrame(folder.path / "contacts.vtp");
        if (ownGrains) requirePairsOfGrains(f.contacts->contacts, f.grains.particles, label + "/contacts.vtp");
    }
    return f;
}

/// Row i of `from` into row j of `to` (every field a time folder holds).
void copyRow(ParticleArrays const& from, Index i, ParticleArrays& to, Index j) { copyGrain(from, i, to, j); }
void copyRow(ContactArrays const& from, Index i, ContactArrays& to, Index j) { copyPair(from, i, to, j); }

/// The rows of `from` at `rows`, in that order.
template <class Arrays>
Arrays subset(Arrays const& from, std::vector<Index> const& rows) {
    Arrays to;
    to.resize(static_cast<Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) copyRow(from, rows[k], to, static_cast<Index>(k));
    return to;
}

/// Every row of every part, part after part.
template <class Arrays>
Arrays concatenate(std::vector<Arrays> const& parts) {
    Index total = 0;
    for (auto const& part : parts) total += part.size();
    Arrays to;
    to.resize(total);
    Index at = 0;
    for (auto const& part : parts) {
        for (Index i = 0; i < part.size(); ++i) copyRow(part, i, to, at++);
    }
    return to;
}

void writeFrame(fs::path const& folder, ParticleArrays const& grains, bool withForces, ContactArrays const* contacts,
                ParticleArrays const& ends, Box const& box, vtkio::FrameInfo info, vtkio::WriteFormat format) {
    vtkio::writeParticles(folder / "particles.vtp", grains, info, format, withForces);
    if (contacts) vtkio::writeContacts(folder / "contacts.vtp", *contacts, ends, box, info, format);
}

/// The processor folders of a case, by number.
std::map<int, fs::path> processorFolders(caseio::CaseDirectory const& run) {
    static std::regex const name("processor([0-9]{1,7})");
    std::map<int, fs::path> found;
    for (auto const& entry : fs::directory_iterator(run.root())) {
        std::smatch m;
        std::string const file = entry.path().filename().string();
        if (std::regex_match(file, m, name)) found[std::stoi(m[1].str())] = entry.path();
    }
    return found;
}

void updateProcessorCollections(fs::path const& folder) {
    caseio::CaseDirectory const part(folder);
    std::vector<std::pair<double, std::string>> listing;
    for (auto const& t : part.times()) listing.emplace_back(t.value, t.name);
    vtkio::updateCollections(folder, listing);
}

}  // namespace

int runDecomposeCase(caseio::CaseDirectory const& run, std::ostream& log, DecomposeOptions const& options) {
    run.removeStaleTemporaries();
    Box const box = readDomain(run, log);
    std::ostringstream quiet;
    ControlSettings const control = readControl(run, quiet);
    auto const format = control.binary ? vtkio::WriteFormat::binary : vtkio::WriteFormat::ascii;
    auto const times = run.select(options.times);
    auto const existing = processorFolders(run);
    if (!existing.empty() && !options.force) {
        throw InputError(existing.begin()->second.string() + ": the case is decomposed already; run with -force to replace its " +
                         std::to_string(existing.size()) + " processor folders");
    }

    // Everything read and checked before anything is written.
    std::vector<Frame> frames;
    for (auto const& t : times) frames.push_back(readFrame(t, t.name));
    ParticleArrays first = frames.front().grains.particles;
    for (Index i = 0; i < first.size(); ++i) first.position.col(i) = box.wrap(first.position.col(i));
    double const reach = interactionReach(run, control, first);
    Decomposition const cut = readDecomposition(run, box, first, reach, log);

    GhostCounts const ghosts = countGhosts(cut, first, box, reach);
    std::vector<caseio::AtomicDirectory> folders;
    for (int k = 0; k < cut.subdomains; ++k) folders.emplace_back(processorDir(run, k));
    for (Frame const& f : frames) {
        ParticleArrays const& all = f.grains.particles;
        std::vector<std::vector<Index>> rows(static_cast<std::size_t>(cut.subdomains));
        std::vector<int> owner(static_cast<std::size_t>(all.size()));
        for (Index i = 0; i < all.size(); ++i) {
            int const k = cut.of(box.wrap(all.position.col(i)));
            owner[static_cast<std::size_t>(i)] = k;
            rows[static_cast<std::size_t>(k)].push_back(i);
        }
        std::vector<std::vector<Index>> pairs(static_cast<std::size_t>(cut.subdomains));
        if (f.contacts) {
            auto const& ids = f.contacts->contacts.ids;
            for (std::size_t q = 0; q < ids.size(); ++q) {
                GrainId const keeper = std::min(ids[q][0], ids[q][1]);
                pairs[static_cast<std::size_t>(owner[static_cast<std::size_t>(all.find(keeper))])].push_back(static_cast<Index>(q));
            }
        }
        vtkio::FrameInfo info = f.grains.info;
        if (!f.grains.hasTime) info.time = f.folder.value;
        for (int k = 0; k < cut.subdomains; ++k) {
            auto const K = static_cast<std::size_t>(k);
            fs::path const folder = folders[K].staging() / f.folder.name;
            fs::create_directories(folder);
            ContactArrays const mine = f.contacts ? subset(f.contacts->contacts, pairs[K]) : ContactArrays{};
            writeFrame(folder, subset(all, rows[K]), f.grains.hasForces, f.contacts ? &mine : nullptr, all, box, info, format);
        }
    }
    for (int k = 0; k < cut.subdomains; ++k) {
        auto const K = static_cast<std::size_t>(k);
        Dictionary place("processor" + std::to_string(k) + "/constant/decomposition");
        place.set("subdomain", static_cast<std::int64_t>(k));
        place.set("numberOfSubdomains", static_cast<std::int64_t>(cut.subdomains));
        auto const [x0, x1] = cut.span(k, 0);
        auto const [y0, y1] = cut.span(k, 1);
        place.set("lower", Eigen::Vector3d(x0, y0, 0.0));
        place.set("upper", Eigen::Vector3d(x1, y1, 0.0));
        place.set("grains", static_cast<std::int64_t>(ghosts.own[K]));
        place.set("ghosts", static_cast<std::int64_t>(ghosts.ghosts[K]));
        place.set("ghostSources", static_cast<std::int64_t>(ghosts.sources[K]));
        fs::create_directories(folders[K].staging() / "constant");
        place.write(folders[K].staging() / "constant" / "decomposition", "decomposition", "constant");
        updateProcessorCollections(folders[K].staging());
    }
    for (auto& folder : folders) folder.commit();
    for (auto const& [k, path] : existing) {
        if (k >= cut.subdomains) fs::remove_all(path);  // from a decomposition into more
    }
    auto const [fewest, most] = std::minmax_element(ghosts.ghosts.begin(), ghosts.ghosts.end());
    double const own = static_cast<double>(first.size()) / cut.subdomains;
    log << "decomposeCase: ghost grains a parallel run would exchange (" << times.front().name << "): " << *fewest << " to "
        << *most << " per subdomain (" << 100.0 * static_cast<double>(*most) / own << " % of a subdomain's mean "
        << own << " grains at most), from up to "
        << *std::max_element(ghosts.sources.begin(), ghosts.sources.end()) << " neighbouring subdomains\n";
    log << "decomposeCase: " << frames.size() << " time folder(s) (" << times.front().name
        << (times.size() > 1 ? " ... " + times.back().name : std::string()) << ") into " << cut.subdomains << " subdomains ("
        << cut.n[0] << " x " << cut.n[1] << ", " << cut.width[0] << " x " << cut.width[1]
        << " m each; interaction range plus skin " << reach << " m); grains per subdomain:";
    for (Index const g : ghosts.own) log << " " << g;
    log << "\n";
    return 0;
}

int runReconstructCase(caseio::CaseDirectory const& run, std::ostream& log, caseio::TimeSelection const& selection) {
    run.removeStaleTemporaries();
    Box const box = readDomain(run, log);
    std::ostringstream quiet;
    ControlSettings const control = readControl(run, quiet);
    auto const format = control.binary ? vtkio::WriteFormat::binary : vtkio::WriteFormat::ascii;
    auto const found = processorFolders(run);
    if (found.empty()) throw InputError(run.root().string() + ": no processor folders to reconstruct (run decomposeCase first)");
    int const count = found.rbegin()->first + 1;
    for (int k = 0; k < count; ++k) {
        if (!found.count(k)) {
            throw InputError(processorDir(run, k).string() + ": missing (the case has processor folders up to processor" +
                             std::to_string(count - 1) + ")");
        }
    }
    if (run.hasSystemDict("decomposeParDict")) {
        Dictionary const d = run.systemDict("decomposeParDict");
        if (auto const n = d.integer("numberOfSubdomains", Range::closed(1, 1 << 20)); n != count) {
            throw d.errorAt("numberOfSubdomains", "'numberOfSubdomains' " + std::to_string(n) + " does not match the " +
                                                      std::to_string(count) + " processor folders of the case");
        }
    }
    caseio::CaseDirectory const zero(found.at(0));
    auto const times = zero.select(selection);
    auto const atTop = run.times();

    std::vector<std::string> done, kept;
    for (auto const& t : times) {
        bool const exists = std::any_of(atTop.begin(), atTop.end(), [&](auto const& f) { return f.value == t.value; });
        if (exists) {
            kept.push_back(t.name);
            continue;
        }
        std::vector<ParticleArrays> parts;
        std::optional<vtkio::FrameInfo> info;
        bool withForces = true, withContacts = true;
        std::map<GrainId, int> holder;
        std::set<std::pair<GrainId, GrainId>> seenPairs;
        std::vector<ContactArrays> contactParts;
        std::vector<std::pair<std::string, std::vector<std::array<GrainId, 2>>>> pairsOf;
        for (int k = 0; k < count; ++k) {
            std::string const label = "processor" + std::to_string(k) + "/" + t.name;
            caseio::TimeFolder folder{t.value, t.name, found.at(k) / t.name};
            if (!fs::is_directory(folder.path)) {
                throw InputError(label + ": missing (processor0 has time " + t.name + ")");
            }
            Frame f = readFrame(folder, label, false);
            if (info && (f.grains.info.step != info->step || f.grains.info.time != info->time)) {
                throw InputError(label + "/particles.vtp: holds step " + std::to_string(f.grains.info.step) +
                                 ", processor0 step " + std::to_string(info->step) + ": a folder from another run");
            }
            if (!info) info = f.grains.info;
            withForces = withForces && f.grains.hasForces;
            withContacts = withContacts && f.contacts.has_value();
            for (GrainId const g : f.grains.particles.id) {
                if (auto const [at, fresh] = holder.emplace(g, k); !fresh) {
                    throw InputError(label + "/particles.vtp: grain " + std::to_string(g) + " is also in processor" +
                                     std::to_string(at->second) + "/" + t.name);
                }
            }
            if (f.contacts) {
                pairsOf.emplace_back(label, f.contacts->contacts.ids);
                for (auto const& ids : f.contacts->contacts.ids) {
                    if (!seenPairs.insert(std::minmax(ids[0], ids[1])).second) {
                        throw InputError(label + "/contacts.vtp: the pair of grains " + std::to_string(ids[0]) + " and " +
                                         std::to_string(ids[1]) + " is held by another processor too");
                    }
                }
                contactParts.push_back(std::move(f.contacts->contacts));
            }
            parts.push_back(std::move(f.grains.particles));
        }
        for (auto const& [label, ids] : pairsOf) {
            for (auto const& pair : ids) {
                for (GrainId const g : pair) {
                    if (!holder.count(g)) {
                        throw InputError(label + "/contacts.vtp: a pair names grain " + std::to_string(g) +
                                         ", which no processor folder holds");
                    }
                }
            }
        }
        // One array of every grain, sorted by id; every pair once.
        ParticleArrays const all = concatenate(parts);
        std::vector<Index> byId(static_cast<std::size_t>(all.size()));
        std::iota(byId.begin(), byId.end(), Index{0});
        std::sort(byId.begin(), byId.end(), [&](Index a, Index b) {
            return all.id[static_cast<std::size_t>(a)] < all.id[static_cast<std::size_t>(b)];
        });
        ParticleArrays const sorted = subset(all, byId);
        ContactArrays const contacts = concatenate(contactParts);
        caseio::AtomicDirectory folder(run.root() / t.name);
        writeFrame(folder.staging(), sorted, withForces, withContacts ? &contacts : nullptr, sorted, box, *info, format);
        folder.commit();
        done.push_back(t.name);
    }
    updateCollections(run);
    log << "reconstructCase: " << count << " processor folders; reconstructed " << done.size() << " time folder(s)";
    if (!done.empty()) log << " (" << done.front() << (done.size() > 1 ? " ... " + done.back() : std::string()) << ")";
    if (!kept.empty()) {
        log << "; " << kept.size() << " already in the case left as they are (" << kept.front()
            << (kept.size() > 1 ? " ... " + kept.back() : std::string()) << "; remove them to reconstruct them again)";
    }
    log << "\n";
    return 0;
}

}  // namespace dem::app
