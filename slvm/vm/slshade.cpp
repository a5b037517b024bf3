// slshade: runs one shader on a test grid and prints what it computed.
//   slshade [--grid WxH] [--param NAME=VALUE]... [--light "SHADER NAME=VALUE ..."]...
//           [--print VAR]... [--iterations N] [--profile] [--profile-report DIR]
//           [--texturepath PATH] [--shaderpath PATH]
//           SHADER(.sl|.slo|NAME)

#include "slvm/compiler/compiler.h"
#include "slvm/compiler/find_shader.h"
#include "slvm/slo.h"
#include "slvm/texture/texture_system.h"
#include "slvm/vm/profile_report.h"
#include "slvm/vm/shading_grid.h"
#include "slvm/vm/test_grid.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace {

using namespace slvm;
using namespace slvm::vm;

// Splits text at each sep, keeping empty items.
std::vector<std::string> Split(const std::string& text, char sep) {
    std::vector<std::string> items;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, sep)) items.push_back(item);
    return items;
}

// Loads a shader named on the command line: a file that exists is read as
// given (.slo read, anything else compiled); any other name is looked up in
// the shader search path as the renderer does (DIR/NAME.slo, else DIR/NAME.sl).
std::shared_ptr<const Shader> LoadShader(const std::string& name, const std::vector<std::string>& dirs,
                                         std::string& error) {
    Program prog;
    if (std::filesystem::is_regular_file(name)) {
        if (std::filesystem::path(name).extension() == ".slo") {
            if (!LoadSlo(name, prog, &error)) return nullptr;
        } else {
            compiler::CompileOptions options;
            options.preprocess.includeDirs = dirs;
            compiler::CompileResult r = compiler::CompileFile(name, options);
            if (!r.ok || r.programs.empty()) {
                std::string text = r.diagnostics.Format();
                error = "cannot compile " + name + (text.empty() ? "" : ":\n" + text);
                return nullptr;
            }
            prog = std::move(r.programs[0]);
        }
    } else if (!compiler::FindShader(name, dirs, prog, nullptr, &error)) {
        error = "shader '" + name + "': " + error;
        return nullptr;
    }
    return Shader::Create(std::move(prog), &error);
}

// Applies NAME=VALUE to an instance, typed by the parameter's declaration.
bool ApplyParam(ShaderInstance& inst, const std::string& assignment, std::string& error) {
    size_t eq = assignment.find('=');
    if (eq == std::string::npos) {
        error = "expected NAME=VALUE, got '" + assignment + "'";
        return false;
    }
    std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
    const Program& prog = inst.shader->program();
    int k = prog.FindParameter(name);
    if (k < 0) {
        error = "shader " + prog.name + " has no parameter '" + name + "'";
        return false;
    }
    const Register& reg = prog.registers[size_t(prog.parameters[size_t(k)].reg)];
    if (reg.type.base == BaseType::String) {
        std::vector<std::string> items = Split(value, ',');
        if (items.empty()) items.push_back("");
        inst.SetString(name, items);
        return true;
    }
    std::vector<float> floats;
    for (const std::string& item : Split(value, ',')) {
        try {
            size_t used = 0;
            floats.push_back(std::stof(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (...) {
            error = "bad number '" + item + "' for parameter '" + name + "'";
            return false;
        }
    }
    inst.Set(name, floats);
    return true;
}

std::string FormatValue(const ValueView& v, int i) {
    std::string out;
    char buf[64];
    int len = v.type.arrayLen > 0 ? v.type.arrayLen : 1;
    for (int e = 0; e < len; ++e) {
        if (v.type.base == BaseType::String) {
            if (e) out += ' ';
            out += v.s[e];
            continue;
        }
        int comps = v.type.Components();
        for (int c = 0; c < comps; ++c) {
            std::snprintf(buf, sizeof buf, "%g", double(v.At(i, c, e)));
            if (!out.empty()) out += ' ';
            out += buf;
        }
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"slshade: run a shader on a test grid"};
    std::string gridSpec = "1x1", shaderName, shaderPath, texturePath, profileReport;
    std::vector<std::string> params, lights, prints;
    int iterations = 0;
    bool profile = false;
    app.add_option("--grid", gridSpec, "grid of WxH vertices");
    auto one = [](CLI::Option* o) { o->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll); };
    one(app.add_option("--param", params, "NAME=VALUE shader parameter"));
    one(app.add_option("--light", lights, "\"SHADER NAME=VALUE ...\" light in camera space"));
    one(app.add_option("--print", prints, "print a global or output variable per point"));
    app.add_option("--iterations", iterations, "rerun N times and report points shaded per second");
    app.add_flag("--profile", profile, "print the execution counters");
    app.add_option("--profile-report", profileReport,
                   "write the execution counters as an HTML report, DIR/index.html (counts even without --profile)");
    app.add_option("--texturepath", texturePath, "colon-separated texture search path");
    app.add_option("--shaderpath", shaderPath,
                   "colon-separated shader search path, searched before the standard shaders");
    app.add_option("shader", shaderName, "shader file (.sl or .slo) or name in the shader search path")
        ->required();
    CLI11_PARSE(app, argc, argv);

    int w = 1, h = 1;
    if (std::sscanf(gridSpec.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1) {
        std::fprintf(stderr, "slshade: bad --grid '%s' (want WxH)\n", gridSpec.c_str());
        return 2;
    }
    // --shaderpath, then the current directory, then the directory of a
    // shader given as a file (its lights may sit beside it), then the
    // standard shaders.
    std::vector<std::string> dirs;
    for (const std::string& d : Split(shaderPath, ':'))
        if (!d.empty()) dirs.push_back(d);
    dirs.push_back(".");
    if (std::filesystem::is_regular_file(shaderName)) {
        std::string beside = std::filesystem::path(shaderName).parent_path().string();
        if (!beside.empty()) dirs.push_back(beside);
    }
    dirs.push_back(compiler::StandardShaderDir());
    std::string error;
    auto shader = LoadShader(shaderName, dirs, error);
    if (!shader) {
        std::fprintf(stderr, "slshade: %s\n", error.c_str());
        return 1;
    }
    ShaderInstance inst(shader);
    for (const std::string& p : params)
        if (!ApplyParam(inst, p, error)) {
            std::fprintf(stderr, "slshade: %s\n", error.c_str());
            return 2;
        }
    std::vector<std::unique_ptr<ShaderInstance>> lightInsts;
    for (const std::string& spec : lights) {
        std::stringstream ss(spec);
        std::string name, item;
        ss >> name;
        auto ls = LoadShader(name, dirs, error);
        if (!ls) {
            std::fprintf(stderr, "slshade: light %s: %s\n", name.c_str(), error.c_str());
            return 1;
        }
        auto li = std::make_unique<ShaderInstance>(ls);
        while (ss >> item)
            if (!ApplyParam(*li, item, error)) {
                std::fprintf(stderr, "slshade: %s\n", error.c_str());
                return 2;
            }
        lightInsts.push_back(std::move(li));
    }
    std::vector<const ShaderInstance*> lightPtrs;
    for (auto& l : lightInsts) lightPtrs.push_back(l.get());

    slvm::texture::TextureSystem textures(texturePath);
    slvm::texture::TexturedServices services(textures);
    ShadingGrid grid(services);
    Profile prof;
    auto runOnce = [&]() -> bool {
        SetupTestGrid(grid, w, h);
        grid.options.profile = profile || !profileReport.empty() ? &prof : nullptr;
        if (shader->program().type == ShaderType::Surface) grid.SetSurface(&inst);
        if (shader->program().type == ShaderType::Displacement) grid.SetDisplacement(&inst);
        if (shader->program().type == ShaderType::Volume) grid.SetAtmosphere(&inst);
        grid.SetLights(lightPtrs);
        if (shader->program().type == ShaderType::Light) {
            grid.SetLights({&inst});
            grid.RunLights();
            return true;
        }
        return grid.Run(inst, &error);
    };
    if (!runOnce()) {
        std::fprintf(stderr, "slshade: %s\n", error.c_str());
        return 1;
    }
    for (const std::string& var : prints) {
        ValueView v = grid.Parameter(inst, var);
        if (v.type.base == BaseType::Error && shader->program().type == ShaderType::Light)
            v = grid.LightGlobal(0, var);
        if (v.type.base == BaseType::Error) v = grid.GlobalView(var);
        if (v.type.base == BaseType::Error) {
            std::fprintf(stderr, "slshade: no variable '%s'\n", var.c_str());
            return 1;
        }
        int n = grid.Size();
        for (int i = 0; i < n; ++i) std::printf("%s\n", FormatValue(v, i).c_str());
    }
    if (iterations > 0) {
        auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < iterations; ++k) runOnce();
        double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double pts = double(iterations) * double(w) * double(h);
        std::printf("%d iterations of %d points: %.6f s, %.0f points/s\n", iterations, w * h, secs,
                    secs > 0 ? pts / secs : 0.0);
    }
    if (profile) std::printf("%s", prof.ToText().c_str());
    if (!profileReport.empty()) {
        if (!WriteProfileReport(prof, profileReport, &error)) {
            std::fprintf(stderr, "slshade: --profile-report: %s\n", error.c_str());
            return 1;
        }
        std::fprintf(stderr, "slshade: profile report written to %s/index.html\n", profileReport.c_str());
    }
    return 0;
}
