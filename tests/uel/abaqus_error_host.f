C     abaqus_error_host.f: calls the Abaqus build of UEL with a negative
C     mode-I fracture energy; the element must report it through
C     STDB_ABQERR and end the analysis through XIT.
      PROGRAM HOST
      IMPLICIT REAL*8 (A-H,O-Z)
      DIMENSION RHS(14,1), AMATRX(14,14), SVARS(8), ENERGY(8),
     1   PROPS(14), COORDS(2,6), U(14), DU(14,1), V(14), A(14),
     2   TIME(2), PARAMS(3), JDLTYP(1,1), ADLMAG(1,1), DDLMAG(1,1),
     3   PREDEF(2,1,6), LFLAGS(5), JPROPS(1)
      DATA PROPS /1.0D13, 1.0D13, 8.1D6, 81.0D6, -40.0D0, 1800.0D0,
     1   2.284D0, 0.12D0, 1.0D0, 1.0D-9, 2.0D-9, 1.0D-5, 0.0D0, 1.0D0/
      DATA COORDS /0.0D0, 0.0D0, 0.01D0, 0.0D0, 0.01D0, 0.0D0,
     1   0.0D0, 0.0D0, 0.0D0, 0.0D0, 0.01D0, 0.0D0/
      SVARS = 0.0D0
      ENERGY = 0.0D0
      U = 0.0D0
      DU = 0.0D0
      LFLAGS = 0
      LFLAGS(1) = 65
      LFLAGS(3) = 1
      JPROPS(1) = 0
      PNEWDT = 1.0D36
      DTIME = 1.0D-3
      CALL UEL(RHS, AMATRX, SVARS, ENERGY, 14, 1, 8, PROPS, 14,
     1   COORDS, 2, 6, U, DU, V, A, 1, TIME, DTIME, 1, 1, 99, PARAMS,
     2   0, JDLTYP, ADLMAG, PREDEF, 1, LFLAGS, 14, DDLMAG, 1, PNEWDT,
     3   JPROPS, 1, 1.0D0)
      WRITE (*, '(A)') 'returned from UEL'
      END
