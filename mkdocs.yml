site_name: triune
site_description: Cognitive agents on a codelet-based architecture — a soft-preconditions behavior network and GLAS.
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  font: false
nav:
  - Home: index.md
  - Guide:
      - The runtime: core.md
      - The behavior network: bn.md
      - GLAS: glas.md
      - The assistive agent: assistive.md
      - MiniGrid: minigrid.md
      - The inspector: inspector.md
      - Reliability: reliability.md
      - Reproduction: reproduction.md
      - Spreading runs: cluster.md
      - Errata: errata.md
  - API reference:
      - triune: api/triune.md
      - triune.core: api/core.md
      - triune.bn: api/bn.md
      - triune.glas: api/glas.md
      - triune.envs: api/envs.md
      - triune.assistive: api/assistive.md
      - triune.minigrid: api/minigrid.md
      - triune.inspector: api/inspector.md
      - triune.baselines: api/baselines.md
      - triune.experiments: api/experiments.md
      - triune.errors: api/errors.md
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            show_source: false
            members_order: source
            inherited_members: true
            show_root_heading: true
            show_if_no_docstring: false
            filters: ["!^_"]
markdown_extensions:
  - tables
  - toc:
      permalink: true
