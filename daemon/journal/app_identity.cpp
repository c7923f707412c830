#include "journal/app_identity.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace indigologd::journal {

namespace {

// FNV-1a, 64 bits: a fingerprint of the content, not a security measure.
void fnv1a(std::uint64_t& hash, const std::string& bytes) {
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 1099511628211ULL;
    }
}

std::string hex(std::uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

// The paths (absolute) and one hash of the paths and contents of `files`.
std::pair<nlohmann::ordered_json, std::string> fingerprint(const std::vector<std::string>& files) {
    nlohmann::ordered_json paths = nlohmann::ordered_json::array();
    std::uint64_t hash = 14695981039346656037ULL;
    for (const std::string& file : files) {
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read " + file + " for the journal's identity");
        const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string path = std::filesystem::absolute(file).lexically_normal().string();
        paths.push_back(path);
        fnv1a(hash, path);
        fnv1a(hash, std::string(1, '\0'));
        fnv1a(hash, content);
        fnv1a(hash, std::string(1, '\0'));
    }
    return {paths, hex(hash)};
}

}  // namespace

nlohmann::ordered_json application_identity(const std::vector<std::string>& files, const std::string& program,
                                            const std::string& controller, const std::vector<std::string>& loaded) {
    auto [paths, hash] = fingerprint(files);
    nlohmann::ordered_json identity = {
        {"files", paths}, {"files_hash", hash}, {"program", program}, {"controller", controller}};
    // The command line's files again (as Prolog names them) are not repeated.
    std::vector<std::string> others;
    for (const std::string& file : loaded) {
        const std::string path = std::filesystem::absolute(file).lexically_normal().string();
        if (std::find(paths.begin(), paths.end(), path) == paths.end()) others.push_back(path);
    }
    auto [loaded_paths, loaded_hash] = fingerprint(others);
    identity["loaded"] = loaded_paths;
    identity["loaded_hash"] = loaded_hash;
    return identity;
}

std::string identity_mismatch(const nlohmann::ordered_json& header, const nlohmann::ordered_json& identity) {
    if (header.value("files", nlohmann::ordered_json()) != identity["files"])
        return "it was written for the files " + header.value("files", nlohmann::ordered_json()).dump() +
               ", this run loads " + identity["files"].dump();
    if (header.value("files_hash", std::string()) != identity["files_hash"].get<std::string>())
        return "the application's files have changed since it was written";
    // Journals written before the loaded files were hashed have no loaded_hash.
    if (header.contains("loaded_hash") && identity.contains("loaded_hash")) {
        if (header.value("loaded", nlohmann::ordered_json()) != identity["loaded"])
            return "it was written when the application loaded " +
                   header.value("loaded", nlohmann::ordered_json()).dump() + ", this run loads " +
                   identity["loaded"].dump();
        if (header.value("loaded_hash", std::string()) != identity["loaded_hash"].get<std::string>())
            return "a file the application loads has changed since it was written";
    }
    if (header.value("program", std::string()) != identity["program"].get<std::string>())
        return "it was written for --program `" + header.value("program", std::string()) + "`, this run has `" +
               identity["program"].get<std::string>() + "`";
    if (header.value("controller", std::string()) != identity["controller"].get<std::string>())
        return "it was written for --controller `" + header.value("controller", std::string()) +
               "`, this run has `" + identity["controller"].get<std::string>() + "`";
    return "";
}

}  // namespace indigologd::journal
