"""Writing edits back into the stylesheet's text keeps everything that did not change."""
import copy
import json

from molstyle.editor.jsontext import dumps, rewrite
from molstyle.resources import stylesheets_dir

TEXT = (stylesheets_dir() / "education.json").read_text()
DATA = json.loads(TEXT)


def edited(change):
    data = copy.deepcopy(DATA)
    change(data)
    out = rewrite(TEXT, data)
    assert json.loads(out) == data
    return out


def test_unchanged_data_gives_the_same_text_byte_for_byte():
    assert rewrite(TEXT, copy.deepcopy(DATA)) == TEXT


def test_a_changed_value_is_the_only_change_in_the_text():
    out = edited(lambda d: d["shaders"][0]["properties"].__setitem__("steps", 3))
    assert out == TEXT.replace('"steps": 4', '"steps": 3')


def test_a_number_keeps_its_spelling_when_a_neighbour_changes():
    out = edited(lambda d: d["lights"][0].__setitem__("strength", 0.5))
    assert '"intensity": 1.0' in out and '"strength": 0.5' in out
    assert out.count("\n") == TEXT.count("\n")


def test_a_new_key_goes_at_the_end_of_its_object_in_the_siblings_style():
    out = edited(lambda d: d["camera"].__setitem__("fov", 40.0))
    assert '"camera":  { "orthographic": false, "bgcolor": [255, 255, 255], "fov": 40.0 },' in out


def test_a_removed_key_takes_its_separator_with_it():
    out = edited(lambda d: d["mapping"].pop("connector"))
    assert '"mapping": { "atom": "school", "post_effects": ["edge"] },' in out


def test_a_list_item_added_keeps_the_others_text():
    light = {"type": "point", "position": [0, 0, 10]}
    out = edited(lambda d: d["lights"].append(light))
    original = TEXT[TEXT.index('{ "type": "directional"'):TEXT.index('"movable": true }') + 17]
    assert original in out and '{ "type": "point", "position": [0, 0, 10] }' in out


def test_moved_items_keep_their_text():
    def swap(d):
        d["shaders"].reverse()
    out = edited(swap)
    assert out.index('"name": "edge"') < out.index('"name": "school"')
    assert '{ "name": "edge", "shader": "edgePost", "properties": { "sample_distance": 1 } }' in out


def test_new_values_are_short_lines_or_one_member_a_line():
    assert dumps({"a": [1, 2]}) == '{ "a": [1, 2] }'
    long = {f"key{i}": "a value of some length" for i in range(5)}
    text = dumps(long, "  ")
    assert text.startswith("{\n    \"key0\"") and text.endswith("\n  }")
    assert json.loads(text) == long


def test_types_are_kept_apart():
    assert rewrite('{"a": 1}', {"a": True}) == '{"a": true}'
    assert rewrite('{"a": 1}', {"a": 1.0}) == '{"a": 1.0}'


def test_a_new_file_gets_one_section_a_line():
    out = rewrite("{}\n", {"camera": {"bgcolor": [0, 0, 0]}, "mapping": {"atom": "a"}})
    assert out == '{\n  "camera": { "bgcolor": [0, 0, 0] },\n  "mapping": { "atom": "a" }\n}\n'
