<?xml vcrsi=
