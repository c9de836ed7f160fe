# Jupyter Book 1.x configuration (Sphinx). Build: jupyter-book build . -W
title: "drilltutor: stick-slip of a drilling pipe under a PI controller"
author: drilltutor developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns:
  - .venv
  - "**/.venv"
  - _build
  - "**/_build"
  - src
  - tests
  - .pytest_cache
  - "**/.pytest_cache"
  - "**/.ipynb_checkpoints"
  - tools
  - benchmarks
  - README.md
  - .ci
  - book/_ext
  - book/_vendor

execute:
  # Notebooks are stored with their outputs and widget state; CI re-executes them with nbval.
  execute_notebooks: "off"

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence
    - deflist

bibtex_bibfiles:
  - references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: true
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  extra_extensions:
    - sphinx_proof
    - sphinx_exercise
  local_extensions:
    drilltutor_sphinx: book/_ext
  config:
    # Figures, tables and equations numbered per chapter ("Fig. 1.2").
    numfig: true
    numfig_secnum_depth: 1
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    html_context:
      default_mode: light
    # Everything the page needs is served from the build: no CDN (see tools/vendor).
    html_static_path: ["book/_vendor"]
    mathjax_path: "mathjax/tex-chtml.js"
    nb_ipywidgets_js:
      "widgets/require.js": {}
      "widgets/embed-amd.js": {}
    html_theme_options:
      use_download_button: true
      use_fullscreen_button: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
    nb_merge_streams: true
    # An explorer's output holds a live widget view and its kernel-free HTML: the static book
    # shows the kernel-free one (no control there needs a kernel).
    nb_mime_priority_overrides:
      - ["html", "application/vnd.jupyter.widget-view+json", null]
      # a captioned drilltutor.tables.table carries a MyST {table}: numbered, {numref}-able
      - ["html", "text/markdown", 25]
    nb_render_markdown_format: myst
