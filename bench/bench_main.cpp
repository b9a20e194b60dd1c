// xform benchmarks: main. Adds the context (compiler, flags, CPU, implementation, seed) to the
// output, registers the benchmarks of every source file in a fixed order, and runs them.
// Own flags: --pool_blocks=N sets the blocks of 1024 items in each op's input pool (default 64;
// --pool_blocks=1 repeats the same 1024 items and shows what the branch predictor learns);
// --buffer_offset=N starts every working buffer N bytes (0, 16, 32, 48; default 0) past a
// 64-byte boundary (16-48: the alignments malloc gives an array of mat4); --max_passes=N caps the
// fixed pass counts of the hierarchy and scene-graph ops (which ignore --benchmark_min_time) at N,
// for smoke runs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "bench_common.hpp"
#include "impl.hpp"
#include "xform_bench_config.hpp"

namespace bench {

std::size_t& pool_blocks() noexcept {
    static std::size_t blocks = 64;
    return blocks;
}

std::size_t& buffer_offset() noexcept {
    static std::size_t offset = 0;
    return offset;
}

std::int64_t& max_passes() noexcept {
    static std::int64_t cap = 0;
    return cap;
}

namespace {
double measure_timer_overhead() noexcept {
    using clock = std::chrono::steady_clock;
    double best = 1.0;
    for (int i = 0; i < 20000; ++i) {
        const clock::time_point t0 = clock::now();
        const clock::time_point t1 = clock::now();
        const double d = std::chrono::duration<double>(t1 - t0).count();
        if (d < best) best = d;
    }
    return best;
}
} // namespace

double timer_overhead_s() noexcept {
    static const double overhead = measure_timer_overhead();
    return overhead;
}

namespace {
std::string cpu_description() {
    std::ifstream in("/proc/cpuinfo");
    std::string line, model, family, modelno, stepping;
    auto value = [](const std::string& l) {
        const std::size_t p = l.find(':');
        return p == std::string::npos ? std::string() : l.substr(l.find_first_not_of(" \t", p + 1));
    };
    while (std::getline(in, line)) {
        if (line.empty()) break;  // first processor only
        if (model.empty() && line.rfind("model name", 0) == 0) model = value(line);
        else if (family.empty() && line.rfind("cpu family", 0) == 0) family = value(line);
        else if (modelno.empty() && line.rfind("model\t", 0) == 0) modelno = value(line);
        else if (stepping.empty() && line.rfind("stepping", 0) == 0) stepping = value(line);
    }
    if (model.empty()) return "unknown";
    std::string s = model;
    if (!family.empty()) s += " (family " + family + ", model " + modelno + ", stepping " + stepping + ")";
    return s;
}

const char* compiler_description() {
#if defined(__clang__)
    return "clang " __clang_version__;
#elif defined(__GNUC__)
    return "GCC " __VERSION__;
#else
    return "unknown";
#endif
}
} // namespace

void add_context() {
    benchmark::AddCustomContext("impl", impl::kName);
    benchmark::AddCustomContext("impl_simd", impl::simd_info());
#if defined(XFORM_BENCH_IMPL_XFORM)
    benchmark::AddCustomContext("xform_asserts", XFORM_ASSERTS_ENABLED ? "on (not a Release build)" : "off");
#endif
    benchmark::AddCustomContext("compiler", compiler_description());
    benchmark::AddCustomContext("compiler_path", XFORM_BENCH_COMPILER);
    benchmark::AddCustomContext("flags", XFORM_BENCH_FLAGS);
    benchmark::AddCustomContext("cplusplus", std::to_string(__cplusplus));
#if defined(__STRICT_ANSI__)
    benchmark::AddCustomContext("gnu_extensions", "off");
#else
    benchmark::AddCustomContext("gnu_extensions", "on");
#endif
    benchmark::AddCustomContext("cpu", cpu_description());
    benchmark::AddCustomContext("seed", std::to_string(kSeed));
    benchmark::AddCustomContext("block_items", std::to_string(kBlock));
    benchmark::AddCustomContext("pool_items", std::to_string(pool_blocks() * kBlock));
    benchmark::AddCustomContext("buffer_offset", std::to_string(buffer_offset()));
    char overhead[32];
    std::snprintf(overhead, sizeof overhead, "%.1f", timer_overhead_s() * 1e9);
    benchmark::AddCustomContext("timer_overhead_ns", overhead);
    benchmark::AddCustomContext("glm_version", XFORM_BENCH_GLM_VERSION);
}

} // namespace bench

int main(int argc, char** argv) {
    // Take the harness's own flags out of argv before Google Benchmark sees them (and before the
    // benchmarks are registered: --max_passes applies at registration).
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--pool_blocks=", 14) == 0) {
            const long blocks = std::strtol(argv[i] + 14, nullptr, 10);
            if (blocks <= 0 || blocks > 4096) {
                std::fprintf(stderr, "bad --pool_blocks (1..4096): %s\n", argv[i]);
                return 1;
            }
            bench::pool_blocks() = static_cast<std::size_t>(blocks);
        } else if (std::strncmp(argv[i], "--buffer_offset=", 16) == 0) {
            const long offset = std::strtol(argv[i] + 16, nullptr, 10);
            if (offset < 0 || offset > 48 || offset % 16 != 0) {
                std::fprintf(stderr, "bad --buffer_offset (0, 16, 32 or 48): %s\n", argv[i]);
                return 1;
            }
            bench::buffer_offset() = static_cast<std::size_t>(offset);
        } else if (std::strncmp(argv[i], "--max_passes=", 13) == 0) {
            const long cap = std::strtol(argv[i] + 13, nullptr, 10);
            if (cap <= 0) {
                std::fprintf(stderr, "bad --max_passes (>= 1): %s\n", argv[i]);
                return 1;
            }
            bench::max_passes() = cap;
        } else {
            argv[out++] = argv[i];
        }
    }
    argc = out;
    bench::add_context();
    bench::register_core();
#if XFORM_BENCH_HAS_ROTATION
    bench::register_rotation();
#endif
#if XFORM_BENCH_HAS_TRANSFORMS
    bench::register_transforms();
#endif
#if XFORM_BENCH_HAS_EULER
    bench::register_euler();
#endif
#if XFORM_BENCH_HAS_LIE
    bench::register_lie();
#endif
#if XFORM_BENCH_HAS_INTERPOLATE
    bench::register_interpolate();
#endif
#if XFORM_BENCH_HAS_HIERARCHY
    bench::register_hierarchy();
#endif
#if XFORM_BENCH_HAS_SCENE_GRAPH
    bench::register_scene_graph();
#endif
#if XFORM_BENCH_HAS_BATCH
    bench::register_batch();
#endif
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
