# garden.yaml -- the YAML form of a scene: the same sections and keys as the
# JSON scenes (docs/scene-format.md lists them all), written the way YAML
# allows. A comment starts with '#' and runs to the end of the line.
# Any file whose name does not end in .json is read as YAML. One document
# per file; anchors, aliases (&a, *a) and tags (!!str) are refused with
# their file:line:col, so every value is written where it is used.

# Block style: one key a line, nesting by indentation.
camera:
  position: [0, 2.2, 7]     # flow style: a short array inline
  look_at: [0, 0.6, 0]
  fov: 45
image:
  width: 400
  height: 300

# A mapping written inline (flow style), as in JSON but without the quotes.
background: {effect: background, environment: sky}
ambient: [0.25, 0.25, 0.25]
time: 1.5                   # seconds: the pond's waves move with it

lights:
  - position: [-6, 10, 8]   # a block sequence: one '-' an element
    color: [0.9, 0.9, 0.85]
  - {position: [8, 6, -4], color: [0.3, 0.3, 0.4]}

# Textures and environments generated in memory: no image files needed.
textures:
  grass: {generate: checker, width: 64, height: 64, filter: nearest}
  bricks: {generate: bricks}
  bricks_normal: {generate: bricks_normal}
environments:
  sky:
    generate: sky             # the analytic sky (size: texels per side)
    size: 512
    spheremap_axes: {center: [0, 1, 0], up: [0, 0, -1]}

materials:
  lawn:
    diffuse: [0.35, 0.7, 0.3]
    texture: grass
  wall:
    ambient: [0.6, 0.6, 0.6]
    diffuse: [1, 1, 1]
    specular: [0.3, 0.3, 0.3]
    shininess: 16
    texture: bricks
    effect: {name: bump, normal_map: bricks_normal}
  pond:
    diffuse: [0, 0.15, 0.25]
    specular: [1, 1, 1]
    shininess: 40
    ior: 1.33
    effect:
      name: fresnel
      environment: sky
  "red ball":                 # a quoted key: names may hold spaces
    diffuse: [0.8, 0.1, 0.1]
    specular: [1, 1, 1]
    shininess: 60

objects:
  - type: quad
    name: lawn
    material: lawn
    corner: [-4, 0, 4]
    edge_u: [8, 0, 0]
    edge_v: [0, 0, -8]
    uv_scale: 4               # a number: the same repeat along u and v
  - type: quad
    name: garden wall
    material: wall
    corner: [-4, 0, -4]
    edge_u: [8, 0, 0]
    edge_v: [0, 1.5, 0]
    uv_scale: [4, 0.75]
  - type: water
    name: pond
    material: pond
    position: [1.6, 0.02, 1.2]
    scale: [1.2, 0.04, 1.2]
    waves:
      - {origin: [0, 0], falloff: 1, amplitude: 0.5, time_rate: -4, frequency: 12}
  - type: sphere
    material: red ball
    center: [-1.4, 0.6, 0.6]
    radius: 0.6
  - type: sphere
    material: pond
    center: [0.4, 0.35, -1.8]
    radius: 0.35
    scale: [1, 1.4, 1]        # an ellipsoid

quality:
  msaa: 4
