# expect: a case is a mapping
- name: x
- dimensions: 2
