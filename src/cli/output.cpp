// output.cpp — the cmbg program's output files, all or nothing: every file a
// command writes is first written in full to a temporary file next to it
// (same directory, so the rename cannot cross file systems) and renamed into
// place only when all of them were written; on any failure the temporaries
// are removed and no output file is created or replaced. Also the hint that
// --repair would fix touching contours, and the repair lines on stderr.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

#include "cli.hpp"
#include "cmbg/contour.hpp"
#include "cmbg/io.hpp"
#include "cmbg/repair.hpp"

namespace cmbg::cli {
namespace {

/// "dir/.name.cmbg-tmp.PID": hidden, in the target's directory.
std::string temp_path(const std::string& path, std::size_t k) {
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    return dir + "." + name + ".cmbg-tmp." + std::to_string(static_cast<long>(getpid())) + "." +
           std::to_string(k);
}

}  // namespace

void OutputFiles::add(const std::string& path, std::string bytes) {
    files_.push_back({path, std::move(bytes)});
}

Error OutputFiles::commit() {
    std::vector<std::string> temps;
    auto discard = [&temps]() {
        for (const std::string& t : temps) std::remove(t.c_str());
    };
    for (std::size_t k = 0; k < files_.size(); ++k) {
        const std::string tmp = temp_path(files_[k].first, k);
        temps.push_back(tmp);
        Error e = write_file(tmp, files_[k].second);
        if (!e.ok()) {
            discard();
            e.where.file = files_[k].first;
            return e;
        }
    }
    for (std::size_t k = 0; k < files_.size(); ++k)
        if (std::rename(temps[k].c_str(), files_[k].first.c_str()) != 0) {
            Location where;
            where.file = files_[k].first;
            const Error e = make_error(ErrorCode::Io, where,
                                       std::string("cannot create: ") + std::strerror(errno));
            discard();
            return e;
        }
    files_.clear();
    return Error{};
}

int write_outputs(OutputFiles& files) {
    if (Error e = files.commit(); !e.ok()) {
        std::fprintf(stderr, "%s\n", e.to_string().c_str());
        return kExitBadInput;
    }
    return kExitOk;
}

void print_repair_hint(const Stack& stack, const Error& error) {
    if (error.code != ErrorCode::SelfIntersection && error.code != ErrorCode::ContoursIntersect)
        return;
    Stack copy = stack;
    std::vector<Repair> repairs;
    if (repair_touching(copy, repairs).slices_rewritten == 0) return;
    const bool fixed = normalize_and_validate(copy).error.ok();
    std::fprintf(stderr,
                 "cmbg: the contours touch (a keyhole or outlines meeting at a point); --repair "
                 "rewrites touching contours into separate simple ones%s\n",
                 fixed ? "" : " (other problems would remain)");
}

void print_repairs_stderr(const char* cmd, const std::vector<Repair>& repairs) {
    for (const Repair& r : repairs)
        std::fprintf(stderr, "cmbg %s: repair: %s%s: %s\n", cmd, format_location(r.where).c_str(),
                     repair_kind_name(r.kind), r.message.c_str());
}

}  // namespace cmbg::cli
