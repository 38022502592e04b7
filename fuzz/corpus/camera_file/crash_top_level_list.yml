%YAML:1.}
-ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ··········· O¥¥¥¥¥OOOOO°°¥OOOOO°°°°OOOOOOO±°°¬OOOOOOOOON4Y?AML23t., 0., 0. ]
