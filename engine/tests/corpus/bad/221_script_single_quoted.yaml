# In a single-quoted YAML string each `'` of the script is written `''`; the error column counts them.
script: {code: 'msg := ''a'' .. 1 -'}
