name: drilltutor
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - numpy
  - scipy
  - sympy
  - cvxpy
  - clarabel
  - matplotlib
  - ipywidgets>=8
  - tqdm
  - jupyter-book>=1,<2
  - ipykernel
  - nodejs
  - pip
  - pip:
      - nbval
      - playwright
      - hypothesis
      - ruff
