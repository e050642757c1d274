// args.cpp — the small option parser shared by the subcommands.
#include <cstdio>
#include <cstdlib>

#include "cli.hpp"

namespace cmbg::cli {

Args::Args(int argc, char** argv, int first) {
    for (int i = first; i < argc; ++i) words_.emplace_back(argv[i]);
    used_.assign(words_.size(), false);
}

bool Args::flag(const std::string& name) {
    for (std::size_t i = 0; i < words_.size(); ++i)
        if (!used_[i] && words_[i] == name) {
            used_[i] = true;
            return true;
        }
    return false;
}

std::string Args::value(const std::string& name, const std::string& fallback) {
    for (std::size_t i = 0; i < words_.size(); ++i) {
        if (used_[i] || words_[i] != name) continue;
        used_[i] = true;
        if (i + 1 >= words_.size()) {
            if (problem_.empty()) problem_ = "option " + name + " needs a value";
            return fallback;
        }
        used_[i + 1] = true;
        return words_[i + 1];
    }
    return fallback;
}

std::vector<std::string> Args::positional() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < words_.size(); ++i)
        if (!used_[i] && (words_[i].empty() || words_[i][0] != '-' || words_[i] == "-"))
            out.push_back(words_[i]);
    return out;
}

std::string Args::problem() const {
    if (!problem_.empty()) return problem_;
    for (std::size_t i = 0; i < words_.size(); ++i)
        if (!used_[i] && words_[i].size() > 1 && words_[i][0] == '-')
            return "unknown option " + words_[i];
    return "";
}

double number_option(Args& args, const std::string& name, double fallback, std::string& problem) {
    const std::string v = args.value(name, "");
    if (v.empty()) return fallback;
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') {
        if (problem.empty()) problem = "option " + name + " needs a number, got '" + v + "'";
        return fallback;
    }
    return x;
}

Method method_option(Args& args, std::string& name, std::string& problem) {
    name = args.value("--method", "cmbg");
    if (name == "bg") return Method::DirectBG;
    if (name != "cmbg" && problem.empty()) problem = "--method must be cmbg or bg, got '" + name + "'";
    return Method::ContourMapBG;
}

int usage_error(const std::string& cmd, const std::string& message) {
    std::fprintf(stderr, "cmbg %s: %s (try cmbg %s --help)\n", cmd.c_str(), message.c_str(),
                 cmd.c_str());
    return kExitUsage;
}

}  // namespace cmbg::cli
