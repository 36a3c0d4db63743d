// main() of the Google Benchmark executables. Unlike BENCHMARK_MAIN, a benchmark that reports an error
// (SkipWithError: a missing input file, a failed import) makes the process exit non-zero, so that a smoke run
// under ctest fails instead of passing with nothing measured.
#include <benchmark/benchmark.h>

#include <cstdio>

namespace {
class ErrorCountingReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs)
            if (run.error_occurred) {
                ++errors;
                std::fprintf(stderr, "benchmark %s failed: %s\n", run.benchmark_name().c_str(), run.error_message.c_str());
            }
        ConsoleReporter::ReportRuns(runs);
    }
    int errors = 0;
};
}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    ErrorCountingReporter reporter;
    const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    if (ran == 0) {
        std::fprintf(stderr, "no benchmark matched the filter\n");
        return 1;
    }
    return reporter.errors == 0 ? 0 : 1;
}
