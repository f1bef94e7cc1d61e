#version 300 es
// Shadow pass: only depth is written; the shadow map has no colour attachment.
precision highp float;

void main() {
}
