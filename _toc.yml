format: jb-book
root: book/intro
parts:
  - caption: Models
    numbered: true
    chapters:
      - file: book/01_friction
      - file: book/02_lumped
      - file: book/03_distributed
      - file: book/04_comparison
      - file: book/05_closed_loop
  - caption: Analysis
    numbered: true
    chapters:
      - file: book/06_legendre
      - file: book/07_theorem1
      - file: book/08_stick_slip
      - file: book/09_practical
      - file: book/09b_beyond
      - file: book/10_pi_design
      - file: book/11_own_string
  - caption: Closing
    chapters:
      - file: book/conclusion
  - caption: Reference
    chapters:
      - file: book/notation
      - file: book/references
      - file: book/paper_vs_drilltutor
      - file: book/errata
