module example.invalid/p2geom-example

go 1.19
