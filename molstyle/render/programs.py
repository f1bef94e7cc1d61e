"""Compiled GL programs, cached by (files, defines), with readable compile errors.

One cache per GL context (`context_programs`), shared by every Renderer on it:
compiling is most of a small molecule's `render_array` on llvmpipe, and the
programs depend only on the files and defines. Passes set their uniforms on every
draw, so a shared program carries no state from one renderer to another. The
cache goes with its context (`release_context_programs`, or with the context
object itself: GL frees a context's programs with it).
"""
from typing import Dict, Mapping, Tuple

import moderngl

from molstyle.errors import MolstyleError
from molstyle.render.glsl import Source, preprocess
from molstyle.resources import shaders_dir


_ATTRIBUTE = "_molstyle_programs"   # where a context keeps its shared cache


class ProgramCache:
    def __init__(self, ctx: moderngl.Context, shared: bool = False):
        self.ctx = ctx
        self.shared = shared      # the context's cache: its users do not release it
        self.compiled = 0         # programs built so far (tests, bench)
        self._programs: Dict[Tuple, moderngl.Program] = {}

    def get(self, vertex: str, fragment: str, defines: Mapping[str, object] = None) -> moderngl.Program:
        key = (vertex, fragment, tuple(sorted((defines or {}).items())))
        program = self._programs.get(key)
        if program is None:
            program = self._programs[key] = self._build(vertex, fragment, defines or {})
            self.compiled += 1
        return program

    def _build(self, vertex: str, fragment: str, defines: Mapping) -> moderngl.Program:
        root = shaders_dir()
        vs = preprocess(root, vertex, {**defines, "VERTEX_SHADER": True})
        fs = preprocess(root, fragment, {**defines, "FRAGMENT_SHADER": True})
        try:
            return self.ctx.program(vertex_shader=vs.text, fragment_shader=fs.text)
        except moderngl.Error as error:
            raise MolstyleError(f"shader {vertex} + {fragment}: {_explain(str(error), vs, fs)}") from None

    def release(self) -> None:
        for program in self._programs.values():
            program.release()
        self._programs.clear()

    def __len__(self) -> int:
        return len(self._programs)


def context_programs(ctx: moderngl.Context) -> ProgramCache:
    """The program cache every renderer on `ctx` shares (made on first use). It lives
    on the context object, so it goes when the context does."""
    cache = getattr(ctx, _ATTRIBUTE, None)
    if cache is None:
        cache = ProgramCache(ctx, shared=True)
        setattr(ctx, _ATTRIBUTE, cache)
    return cache


def release_context_programs(ctx: moderngl.Context) -> None:
    """Release the shared programs of `ctx` (before releasing the context itself)."""
    cache = getattr(ctx, _ATTRIBUTE, None)
    if cache is not None:
        cache.release()
        delattr(ctx, _ATTRIBUTE)


def _explain(message: str, vs: Source, fs: Source) -> str:
    source = fs if "fragment_shader" in message else vs
    lines = [line.strip() for line in source.explain(message).splitlines() if line.strip()]
    return " | ".join(line for line in lines if not set(line) <= {"=", "-"})


def set_uniforms(program: moderngl.Program, values: Mapping[str, object]) -> None:
    """Write each value whose uniform the program uses (unused ones are compiled out)."""
    for name, value in values.items():
        member = program.get(name, None)
        if member is not None:
            member.value = value
