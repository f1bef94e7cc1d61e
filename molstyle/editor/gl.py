"""Dear ImGui's draw lists drawn with moderngl, in the window's own GL context.

No second context and no PyOpenGL: the vertex and index buffers ImGui fills are
copied into moderngl buffers, and each draw command is one indexed draw with its
clip rectangle as the scissor. Textures (the font atlas) follow ImGui's
"renderer has textures" protocol: created, updated and destroyed on request.
The programs are GLSL ES 3.00 files under shaders/editor/ (PROGRAM).
"""
import ctypes
from typing import Dict

import moderngl
import numpy as np

from molstyle.editor.programs import PROGRAM
from molstyle.errors import MolstyleError
from molstyle.render.glsl import preprocess
from molstyle.resources import shaders_dir


class ImGuiRenderer:
    def __init__(self, ctx: moderngl.Context, imgui):
        self.ctx, self.imgui = ctx, imgui
        self.program = _program(ctx, *PROGRAM)
        self.vbo = ctx.buffer(reserve=1 << 16, dynamic=True)
        self.ibo = ctx.buffer(reserve=1 << 16, dynamic=True)
        size = imgui.VERTEX_SIZE
        assert (imgui.VERTEX_BUFFER_POS_OFFSET, imgui.VERTEX_BUFFER_UV_OFFSET,
                imgui.VERTEX_BUFFER_COL_OFFSET, size) == (0, 8, 16, 20), "unexpected ImDrawVert layout"
        self.vao = ctx.vertex_array(self.program, [(self.vbo, "2f 2f 4f1", "a_position", "a_uv", "a_color")],
                                    index_buffer=self.ibo, index_element_size=imgui.INDEX_SIZE)
        self.textures: Dict[int, moderngl.Texture] = {}
        io = imgui.get_io()
        io.backend_flags |= imgui.BackendFlags_.renderer_has_textures
        platform = imgui.get_platform_io()
        limit = ctx.info["GL_MAX_TEXTURE_SIZE"]
        platform.renderer_texture_max_width = platform.renderer_texture_max_height = limit

    # -- textures --------------------------------------------------------------------

    def _update_textures(self) -> None:
        status = self.imgui.ImTextureStatus
        for tex in self.imgui.get_platform_io().textures:
            if tex.status == status.want_create:
                texture = self.ctx.texture((tex.width, tex.height), 4, self._pixels(tex))
                texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
                texture.repeat_x = texture.repeat_y = False
                self.textures[texture.glo] = texture
                tex.set_tex_id(texture.glo)
                tex.status = status.ok
            elif tex.status == status.want_updates:
                # small atlases: writing the whole texture is simpler than sub-rectangles
                self.textures[tex.tex_id].write(self._pixels(tex))
                tex.status = status.ok
            elif tex.status == status.want_destroy:
                texture = self.textures.pop(tex.tex_id, None)
                if texture is not None:
                    texture.release()
                tex.set_tex_id(0)
                tex.status = status.destroyed

    @staticmethod
    def _pixels(tex) -> bytes:
        return np.ascontiguousarray(tex.get_pixels_array()).tobytes()

    # -- drawing ---------------------------------------------------------------------

    def render(self, draw_data, target: moderngl.Framebuffer, fb_size, scale) -> None:
        self._update_textures()
        width, height = fb_size
        if width <= 0 or height <= 0:
            return
        target.use()
        self.program["u_display_size"].value = tuple(draw_data.display_size)
        self.program["t_texture"].value = 0
        self.ctx.enable_only(moderngl.BLEND)
        self.ctx.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA
        self.ctx.blend_equation = moderngl.FUNC_ADD
        try:
            for commands in draw_data.cmd_lists:
                self._upload(commands)
                for command in commands.cmd_buffer:
                    self._draw(command, height, scale)
        finally:
            self.ctx.scissor = None
            self.ctx.disable(moderngl.BLEND)

    def _upload(self, commands) -> None:
        imgui = self.imgui
        for buffer, source, item in ((self.vbo, commands.vtx_buffer, imgui.VERTEX_SIZE),
                                     (self.ibo, commands.idx_buffer, imgui.INDEX_SIZE)):
            data = ctypes.string_at(source.data_address(), source.size() * item)
            if len(data) > buffer.size:
                buffer.orphan(max(len(data), 2 * buffer.size))
            buffer.write(data)

    def _draw(self, command, fb_height: int, scale) -> None:
        x0, y0, x1, y1 = (c * s for c, s in zip(command.clip_rect, (*scale, *scale)))
        if x1 <= x0 or y1 <= y0:
            return
        self.ctx.scissor = (int(x0), int(fb_height - y1), int(x1 - x0), int(y1 - y0))
        texture = self.textures.get(command.tex_ref.get_tex_id())
        if texture is not None:
            texture.use(location=0)
        self.vao.render(moderngl.TRIANGLES, vertices=command.elem_count, first=command.idx_offset)

    def release(self) -> None:
        for texture in self.textures.values():
            texture.release()
        self.textures.clear()
        for tex in self.imgui.get_platform_io().textures:
            tex.set_tex_id(0)
            tex.status = self.imgui.ImTextureStatus.destroyed
        self.vao.release()
        self.vbo.release()
        self.ibo.release()
        self.program.release()


def _program(ctx: moderngl.Context, vertex: str, fragment: str, defines) -> moderngl.Program:
    """The panel's program, from its GLSL ES files through the project's preprocessor."""
    vs = preprocess(shaders_dir(), vertex, {**defines, "VERTEX_SHADER": True})
    fs = preprocess(shaders_dir(), fragment, {**defines, "FRAGMENT_SHADER": True})
    try:
        return ctx.program(vertex_shader=vs.text, fragment_shader=fs.text)
    except moderngl.Error as error:
        raise MolstyleError(f"shader {vertex} + {fragment}: {fs.explain(vs.explain(str(error)))}") from None
