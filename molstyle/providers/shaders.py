"""ShaderProvider: the mapping resolved to registered shaders with their properties."""
from dataclasses import dataclass, field
from typing import Dict, Mapping, Tuple, Type

from molstyle.errors import MolstyleError
from molstyle.shading.registry import OBJECT, POST, Shader, registry
from molstyle.style.model import Style


_ARTICLE = {OBJECT: "an object", POST: "a post"}


@dataclass(frozen=True)
class ResolvedShader:
    instance: str                       # the stylesheet's name for it
    shader: Type[Shader]                # the registered class
    properties: Mapping[str, object]    # every declared property, defaulted

    @property
    def uniforms(self):
        return self.shader.uniforms(self.properties)


@dataclass(frozen=True)
class SceneShaders:
    atom: ResolvedShader
    connector: ResolvedShader
    post_effects: Tuple[ResolvedShader, ...]
    # every object-shader instance the mapping and the rules use, by name, mapping first
    objects: Mapping[str, ResolvedShader] = field(default_factory=dict)


class ShaderProvider:
    def resolve(self, style: Style) -> SceneShaders:
        atom = self._one(style, style.mapping.atom, OBJECT, "mapping.atom")
        connector = self._one(style, style.mapping.connector, OBJECT, "mapping.connector")
        return SceneShaders(
            atom=atom,
            connector=connector,
            post_effects=tuple(self._one(style, name, POST, f"mapping.post_effects[{i}]")
                               for i, name in enumerate(style.mapping.post_effects)),
            objects=self._objects(style, atom, connector),
        )

    def _objects(self, style: Style, atom, connector) -> Dict[str, ResolvedShader]:
        objects = {atom.instance: atom, connector.instance: connector}
        for i, rule in enumerate(style.rules):
            for key in ("atom", "connector"):
                name = getattr(rule, key)
                if name is not None and name not in objects:
                    objects[name] = self._one(style, name, OBJECT, f"rules[{i}].{key}")
        return objects

    def _one(self, style: Style, name: str, kind: str, where: str) -> ResolvedShader:
        # The loader already checks these; a Style built in code gets the same care.
        instance = style.shaders.get(name)
        if instance is None:
            raise MolstyleError(f"{style.source or style.name}: {where} names shader instance {name!r}, which the stylesheet does not define")
        shader = registry().get(instance.shader)
        if shader is None or shader.kind != kind:
            raise MolstyleError(f"{style.source or style.name}: {where} needs {_ARTICLE[kind]} shader, {name!r} is {instance.shader!r}")
        properties = {**shader.defaults(), **dict(instance.properties)}
        return ResolvedShader(name, shader, properties)
