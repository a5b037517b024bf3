#include "slvm/compiler/compiler.h"

#include "slvm/compiler/builtins.h"
#include "slvm/compiler/codegen.h"
#include "slvm/compiler/hints.h"
#include "slvm/compiler/lexer.h"
#include "slvm/compiler/parser.h"
#include "slvm/compiler/storage.h"
#include "slvm/compiler/typecheck.h"

namespace slvm::compiler {

namespace {

CompileResult Compile(const std::string& name, const std::string* source, const CompileOptions& options) {
    CompileResult result;
    Diagnostics& diags = result.diagnostics;
    diags.SetWarningsEnabled(options.warnings);
    std::string text;
    if (!options.runPreprocessor && source) {
        diags.AddFile(name);
        text = *source;
    } else if (!Preprocess(name, source, options.preprocess, text, diags)) {
        return result;
    }
    std::vector<Token> tokens = Tokenize(text, diags.AddFile(name), diags);
    std::unique_ptr<TranslationUnit> unit = Parse(tokens, diags);
    Checker checker(diags, BuiltinTable::Get());
    checker.mainFile = diags.AddFile(name);
    checker.CheckUnit(*unit);
    bool anyShader = false;
    for (auto& item : unit->items) anyShader |= dynamic_cast<ShaderDecl*>(item.get()) != nullptr;
    if (!anyShader && diags.ErrorCount() == 0)
        diags.Error({diags.AddFile(name), 1, 1}, "no shader definition (surface, displacement, light, volume or imager)");
    // Code is generated even after type errors, to report the storage-class
    // rules too; it is only kept when everything is clean.
    bool typeErrors = diags.ErrorCount() > 0;

    std::vector<VarDeclStmt*> fileScope;
    for (auto& item : unit->items) {
        if (auto v = dynamic_cast<VarDeclStmt*>(item.get())) {
            fileScope.push_back(v);
            continue;
        }
        auto shader = dynamic_cast<ShaderDecl*>(item.get());
        if (!shader) continue;
        shader->fileScopeDecls = fileScope;
        ProgramBuilder builder;
        builder.mainFile = checker.mainFile;
        CodeGen gen(builder, diags);
        shader->Generate(gen);
        InferStorage(builder, &diags);
        CheckGlobalWrites(builder, diags);
        if (typeErrors || diags.ErrorCount() > 0) continue;
        Optimize(builder, options.optimize);
        InferStorage(builder, nullptr);
        result.programs.push_back(Finalize(builder, diags.Files()));
        FindHintSites(builder, result.programs.back());
    }
    result.ok = diags.ErrorCount() == 0;
    if (!result.ok) result.programs.clear();
    return result;
}

} // namespace

CompileResult CompileFile(const std::string& path, const CompileOptions& options) {
    return Compile(path, nullptr, options);
}

CompileResult CompileSource(const std::string& source, const std::string& name, const CompileOptions& options) {
    return Compile(name, &source, options);
}

} // namespace slvm::compiler
