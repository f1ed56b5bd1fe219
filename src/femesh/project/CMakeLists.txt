# project: the project file, building a project's mesh and model, exporting it;
# re-fitting a template, and batches of subjects (locally and on Slurm).
femesh_layer(project
  batch_manifest.cpp
  batch_report.cpp
  batch_subject.cpp
  build_project.cpp
  build_project_model.cpp
  ct_cell_arrays.cpp
  export_project.cpp
  meshing_keywords.cpp
  mesh_thumbnail.cpp
  meshing_option_table.cpp
  project_description.cpp
  project_json.cpp
  refit_project.cpp
  run_batch.cpp
  run_command.cpp
  slurm_batch.cpp)
