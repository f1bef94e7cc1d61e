"""The stylesheet in DESIGN.md §2, verbatim, loads and gives exactly its values."""
from molstyle.shading.registry import registry
from molstyle.style.loader import load_style, load_style_text
from molstyle.style.model import CameraSettings, LightSettings

DESIGN_EXAMPLE = """\
{
  "camera":  { "orthographic": false, "bgcolor": [255, 255, 255] },
  "shaders": [
    { "name": "school", "shader": "toon",
      "properties": { "outline_bias": 0.0, "scale": 0.5, "bias": 0.5, "exponent": 1, "steps": 4 } },
    { "name": "edge", "shader": "edgePost", "properties": { "sample_distance": 1 } }
  ],
  "mapping": { "atom": "school", "connector": "school", "post_effects": ["edge"] },
  "lights":  [
    { "type": "directional", "position": [10, 10, 10], "color": [255, 255, 255],
      "intensity": 1.0, "shadow": "soft", "strength": 0.6, "movable": true }
  ]
}
"""


def test_design_example_gives_its_values():
    style = load_style_text(DESIGN_EXAMPLE, source="design.json")
    assert style.warnings == ()
    assert style.camera == CameraSettings(orthographic=False, bgcolor=(255, 255, 255))
    assert list(style.shaders) == ["school", "edge"]
    school, edge = style.shaders["school"], style.shaders["edge"]
    assert school.shader == "toon" and edge.shader == "edgePost"
    given = {"outline_bias": 0.0, "scale": 0.5, "bias": 0.5, "exponent": 1.0, "steps": 4}
    assert {k: school.properties[k] for k in given} == given
    assert isinstance(school.properties["steps"], int) and isinstance(school.properties["exponent"], float)
    assert edge.properties["sample_distance"] == 1
    assert (style.mapping.atom, style.mapping.connector, style.mapping.post_effects) == \
        ("school", "school", ("edge",))
    assert style.lights == (LightSettings(type="directional", position=(10.0, 10.0, 10.0),
                                          color=(255, 255, 255), intensity=1.0, shadow="soft",
                                          strength=0.6, movable=True),)


def test_every_instance_holds_every_declared_property():
    style = load_style_text(DESIGN_EXAMPLE)
    for instance in style.shaders.values():
        declared = registry()[instance.shader].defaults()
        assert set(instance.properties) == set(declared)
    assert style.shaders["school"].properties["outline_color"] == (0, 0, 0)


def test_education_json_is_the_design_example():
    """The built-in education style demonstrates the designers' exact format."""
    education = load_style("education")
    example = load_style_text(DESIGN_EXAMPLE)
    for field in ("camera", "shaders", "mapping", "lights", "representation"):
        assert getattr(education, field) == getattr(example, field), field
