# sources.sh -- the core files and libraries the fuzz targets link, sourced
# by tools/fuzz.sh (the fuzzing build) and tests/cli/fuzz_regressions.sh
# (the replay build), so that a new dependency of a core file is added once
# and both builds see it.
# scene_schema.c's tables name texgen's generators (texgen.c, with image.c,
# which reads and writes PNG through png_decode.c and png_encode.c, compares
# through image_compare.c, and file_write.c; the model texture form's roles are model_roles.c's).
# fuzz_png fuzzes that decoder through image.c, no module.
fuzz_scene_src="core/scene.c core/scene_check.c core/scene_doc.c core/scene_materials.c
           core/scene_objects.c core/quality.c core/error.c core/envmap.c core/optics.c core/file_read.c
           core/scene_schema.c core/suggest.c core/texgen.c core/image.c core/png_decode.c core/png_encode.c
           core/image_compare.c core/file_write.c core/model_roles.c"
fuzz_image_src="core/image.c core/png_decode.c core/png_encode.c core/image_compare.c core/error.c core/file_read.c core/file_write.c"
# fuzz_descriptor checks descriptors through plugin.c, which keeps a batch's
# libraries loaded through plugin_share.c.
fuzz_plugin_src="core/plugin.c core/plugin_share.c"
# fuzz_model reads through the model module (model_assimp.so), as fuzz_image
# through the image module: SCENE_MODULE_DIR.
fuzz_model_src="core/model.c core/model_ply.c core/module_open.c core/mesh.c core/mesh_normals.c
           core/mesh_copy.c core/mesh_seams.c core/optics.c core/model_roles.c core/error.c
           core/file_read.c"
# image.c and file_write.c lock (several encoder threads): -pthread.
fuzz_libs="$(pkg-config --libs libfyaml libpng) -lz -ldl -lm -pthread"
