// quintess diff A.png B.png [-o DIFF.png] [--threshold T] [--max-bad N]
// Exit status: 0 the same (at most N pixels over the threshold), 1 different, 2 error.
#include <cstdio>

#include "commands.h"
#include "quintess/image.h"

namespace quintess::cli {
namespace {

struct DiffArgs {
    std::string a, b, output;
    int threshold = 8;
    size_t maxBad = 0;
};

int runDiff(const DiffArgs& args) {
    Result<Image> a = readPng(args.a);
    if (!a) return fail("diff", a.error().message);
    Result<Image> b = readPng(args.b);
    if (!b) return fail("diff", b.error().message);
    const ImageDiffResult r = diffImages(*a, *b, {args.threshold, args.maxBad});
    if (r.sizeMismatch) {
        std::printf("different: sizes %ux%u and %ux%u\n", a->width, a->height, b->width, b->height);
        return 1;
    }
    if (!args.output.empty())
        if (Status st = writePng(r.diff, args.output); !st) return fail("diff", st.error().message);
    std::printf("%s: %zu of %zu pixels differ by more than %d (max difference %d, %zu allowed)\n",
                r.same ? "same" : "different", r.badPixels, size_t(a->width) * a->height,
                args.threshold, r.maxDifference, args.maxBad);
    return r.same ? 0 : 1;
}

} // namespace

void addDiffCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<DiffArgs>();
    CLI::App* cmd = app.add_subcommand("diff", "Compare two PNG images pixel by pixel "
                                               "(exit 0 same, 1 different, 2 error)");
    cmd->add_option("A", args->a, "First image (PNG)")->required();
    cmd->add_option("B", args->b, "Second image (PNG)")->required();
    cmd->add_option("-o,--output", args->output, "Write a diff image: bad pixels red");
    cmd->add_option("--threshold", args->threshold,
                    "A pixel is bad when a channel differs by more than T (0-255)")
        ->check(CLI::Range(0, 255))->capture_default_str();
    cmd->add_option("--max-bad", args->maxBad, "Number of bad pixels still accepted as the same")
        ->capture_default_str();
    cmd->callback([args, &exitCode] { exitCode = runDiff(*args); });
}

} // namespace quintess::cli
