// Every ```toml snippet in docs/scene-format.md renders: each is completed with what it leaves
// out (a camera, an object, the [animation] its [test] frames need), its meshes are the
// repository's (scenes/meshes/), and `brougham render` must exit 0 and write the frame. A
// snippet that names a file that does not exist, or a key the parser does not know, fails here.

#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "support/cli_process.hpp"

using namespace brougham::testing_support;
namespace fs = std::filesystem;

namespace {

struct Snippet {
    int line = 0; // of the opening fence, 1-based
    std::string text;
};

std::vector<Snippet> toml_snippets(const fs::path& markdown) {
    std::ifstream in(markdown);
    std::vector<Snippet> snippets;
    bool inside = false;
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (!inside && line == "```toml") {
            inside = true;
            snippets.push_back({number, ""});
        } else if (inside && line == "```") {
            inside = false;
        } else if (inside) {
            snippets.back().text += line + "\n";
        }
    }
    return snippets;
}

bool has_table(const std::string& text, const std::string& header) {
    return std::regex_search(text, std::regex("(^|\\n)" + header));
}

// The scenes one snippet stands for: itself, completed; a snippet of bare `orientation = …`
// lines (the forms of one key) is one scene per line.
std::vector<std::string> scenes_of(const std::string& snippet) {
    std::vector<std::string> bodies;
    if (!has_table(snippet, "\\[")) {
        std::istringstream lines(snippet);
        for (std::string line; std::getline(lines, line);)
            if (line.starts_with("orientation"))
                bodies.push_back("[[object]]\nmesh = \"meshes/cube.obj\"\n" + line + "\n");
    } else {
        bodies.push_back(snippet);
    }
    std::vector<std::string> scenes;
    for (const std::string& body : bodies) {
        std::string scene;
        if (!has_table(body, "\\[camera\\]"))
            scene += "[camera]\nposition = [0, 1, 4]\nlook_at = [0, 0, 0]\n";
        if (has_table(body, "\\[test\\]") && body.find("frames = [") != std::string::npos &&
            !has_table(body, "\\[animation\\]"))
            scene += "[animation]\nframes = 60\n";
        if (!has_table(body, "\\[\\[object\\]\\]"))
            scene += "[[object]]\nmesh = \"meshes/cube.obj\"\n";
        scenes.push_back(scene + body);
    }
    return scenes;
}

} // namespace

TEST(SceneFormatDoc, EverySnippetRenders) {
    const fs::path doc = fs::path(BROUGHAM_SOURCE_DIR) / "docs/scene-format.md";
    const std::vector<Snippet> snippets = toml_snippets(doc);
    ASSERT_GE(snippets.size(), 10u) << "no ```toml blocks found in " << doc;
    TempDir dir;
    fs::create_directory_symlink(fs::path(BROUGHAM_SOURCE_DIR) / "scenes/meshes",
                                 dir.path / "meshes");
    int rendered = 0;
    int for_programs = 0;
    for (const Snippet& snippet : snippets) {
        // The page shows one material for a shader a program adds (the example's toon shader):
        // the stock brougham cannot draw it, and examples/custom_shader's own check does.
        if (snippet.text.find("shading = \"toon\"") != std::string::npos) {
            ++for_programs;
            continue;
        }
        const std::vector<std::string> scenes = scenes_of(snippet.text);
        EXPECT_FALSE(scenes.empty()) << "scene-format.md:" << snippet.line << ": nothing to render";
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            const std::string name =
                "snippet_" + std::to_string(snippet.line) + "_" + std::to_string(i);
            write_file(dir.path / (name + ".toml"), scenes[i]);
            const ProcessResult run =
                run_brougham(dir, "render " + name + ".toml --width 32 --height 24 --frames 0 -o " +
                                      name + ".png");
            EXPECT_EQ(run.exit_code, 0) << "docs/scene-format.md:" << snippet.line << "\n"
                                        << scenes[i] << run.err;
            EXPECT_TRUE(fs::exists(dir.path / (name + ".png")))
                << "docs/scene-format.md:" << snippet.line;
            ++rendered;
        }
    }
    EXPECT_GE(rendered, 13); // 11 snippets, one of them three orientation forms
    EXPECT_EQ(for_programs, 1);
}
