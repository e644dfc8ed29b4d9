- macro: m
  condition:
    (a in (
"/usr/local/bin/x.sh",
    "-c"
    )  )
