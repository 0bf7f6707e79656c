# The Ishigami function through the whole pipeline (SALib design -> ibis sweep -> SALib analysis).
name: ishigami
analytic: ishigami
method: sobol
samples: 1024
sampling_seed: 7
bootstrap: 200
