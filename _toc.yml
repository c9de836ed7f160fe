format: jb-book
root: book/intro
parts:
  - caption: Models
    chapters:
      - file: book/01_friction
  - caption: Reference
    chapters:
      - file: book/errata
