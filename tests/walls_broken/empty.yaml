# broken: nothing but this comment
