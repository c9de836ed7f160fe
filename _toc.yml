format: jb-book
root: book/intro
parts:
  - caption: Models
    chapters:
      - file: book/01_friction
  - caption: Analysis
    chapters:
      - file: book/06_legendre
  - caption: Reference
    chapters:
      - file: book/errata
