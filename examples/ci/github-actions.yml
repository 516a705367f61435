# A GitHub Actions job that checks a pull request of gfobench for regressions: it builds the
# target branch and the change on the same runner, then
#   1. runs the same trials with both builds, interleaved (gfobench compare-builds), and
#   2. counts the instructions of both builds' workloads (scripts/instruction-count.sh).
# Exit status 1 of either (a regression) fails the job; 3 (inconclusive: too few trials) and 0
# pass. Copy it to .github/workflows/ in a repository that holds gfobench.
name: regressions
on: pull_request
jobs:
  compare-builds:
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - name: Build the change
        run: scripts/build.sh -DGFO_NATIVE=OFF
      - name: Build the target branch
        run: |
          git worktree add ../base "origin/${{ github.base_ref }}"
          (cd ../base && scripts/build.sh -DGFO_NATIVE=OFF)
      - name: Paired timing comparison
        run: |
          status=0
          build/cli/gfobench compare-builds ../base/build/cli/gfobench build/cli/gfobench \
            campaigns/timing.toml --out out/compare-builds --format md > compare-builds.md ||
            status=$?
          cat compare-builds.md >> "$GITHUB_STEP_SUMMARY"
          [ "$status" -ne 1 ] && [ "$status" -ne 2 ]
      - name: Instruction counts
        run: |
          # -DGFO_NATIVE=OFF above: valgrind cannot run AVX-512 instructions.
          (cd ../base && cmake --build build --target instruction_count)
          cmake --build build --target instruction_count
          scripts/instruction-count.sh ../base/build --out base.json
          scripts/instruction-count.sh build --out new.json
          scripts/instruction_count.py compare base.json new.json
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: compare-builds
          path: out/compare-builds
