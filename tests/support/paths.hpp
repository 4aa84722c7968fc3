#pragma once
// Where the tests find the source tree and the `semta` program. Defined in
// one translation unit (paths.cpp) so that every other test file compiles
// the same in any checkout (ccache shares their objects between worktrees).
namespace semta::test {
extern const char* const kSourceDir;  // the repository root
extern const char* const kSemtaBinary;  // build/<preset>/semta
}  // namespace semta::test
